# Fails when a user-visible string of the GUI has no Croatian or French translation.
# Runs lupdate over the sources into copies of the .ts files (the originals stay as they are)
# and lists every message left unfinished.
#   cmake -DLUPDATE=... -DSOURCES="a.cpp;b.cpp" -DTS_FILES="x.ts;y.ts" -DWORK_DIR=... -P this
file(MAKE_DIRECTORY "${WORK_DIR}")
set(failed FALSE)
foreach(ts IN LISTS TS_FILES)
    get_filename_component(name "${ts}" NAME)
    set(copy "${WORK_DIR}/${name}")
    file(COPY_FILE "${ts}" "${copy}")
    execute_process(
        COMMAND "${LUPDATE}" -silent -no-obsolete -locations none ${SOURCES} -ts "${copy}"
        RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "lupdate failed on ${name}: ${out}${err}")
    endif()
    file(READ "${copy}" text)
    string(REPLACE ";" "," text "${text}") # a CMake list separator; for display only
    # One <message> per string: list the sources of those still unfinished.
    string(REGEX MATCHALL "<source>[^<]*</source>[ \n\t]*(<comment>[^<]*</comment>[ \n\t]*)?<translation type=\"unfinished\"" unfinished "${text}")
    list(LENGTH unfinished count)
    if(count GREATER 0)
        set(failed TRUE)
        message("${name}: ${count} strings without a translation:")
        foreach(m IN LISTS unfinished)
            string(REGEX REPLACE "<source>([^<]*)</source>.*" "\\1" source "${m}")
            message("  ${source}")
        endforeach()
    else()
        message("${name}: complete")
    endif()
endforeach()
if(failed)
    message(FATAL_ERROR "Translations are incomplete: run `cmake --build build/release --target tandem_lupdate` and fill in translations/*.ts")
endif()
