// libFuzzer target for the imglab reader (core/annotation/imglabdataset): arbitrary bytes are
// read as a dataset file. Nothing may crash (ASan, UBSan); check() and load() must agree; a
// file that loads must save, and what it saves must load back to the same dataset (parts in
// dlib's order, by name) and save again to the same bytes. Anything else aborts, which
// libFuzzer reports as a crash and keeps as an artifact.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <QByteArray>
#include <QStringList>

#include "annotation/imglabdataset.h"

using namespace tandem;

namespace {

#define FUZZ_CHECK(condition)                                                                      \
    do {                                                                                           \
        if (!(condition)) {                                                                        \
            std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #condition); \
            std::abort();                                                                          \
        }                                                                                          \
    } while (false)

/** The dataset as save() writes it: parts sorted by the bytes of their names, as dlib's map. */
ImglabDataset saved(ImglabDataset d)
{
    for (ImglabImage& image : d.images) {
        for (ImglabBox& b : image.boxes) {
            std::stable_sort(b.parts.begin(), b.parts.end(),
                [](const ImglabBox::Part& l, const ImglabBox::Part& r) {
                    return l.name.toUtf8() < r.name.toUtf8();
                });
        }
    }
    return d;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));
    const QString name = QStringLiteral("fuzz.xml");
    QStringList all;
    QStringList positions;
    const auto checked = ImglabDataset::fromXml(bytes, name, &all, false, &positions);
    QStringList first;
    const auto loaded = ImglabDataset::fromXml(bytes, name, &first, true);
    FUZZ_CHECK(checked.has_value() == loaded.has_value());
    FUZZ_CHECK(checked.has_value() == all.isEmpty());
    if (!loaded) {
        FUZZ_CHECK(first.size() == 1 && first[0] == all[0]);
        for (const QString& e : all) {
            FUZZ_CHECK(e.startsWith(name + QLatin1Char(':')));
        }
        return 0;
    }
    FUZZ_CHECK(*checked == *loaded);
    FUZZ_CHECK(positions.size() == qsizetype(loaded->images.size()));

    const QByteArray once = loaded->toXml();
    QStringList errors;
    const auto again = ImglabDataset::fromXml(once, name, &errors);
    if (!again) {
        std::fprintf(stderr, "saved file refused: %s\n", qPrintable(errors.value(0)));
    }
    FUZZ_CHECK(again.has_value());
    ImglabDataset expected = saved(*loaded);
    // The bytes' encoding may change (ISO-8859-1 that would read back as UTF-8), never a string.
    expected.latin1Bytes = again->latin1Bytes;
    FUZZ_CHECK(*again == expected);
    const QByteArray twice = again->toXml();
    FUZZ_CHECK(twice == once || again->latin1Bytes != loaded->latin1Bytes);
    const auto third = ImglabDataset::fromXml(twice, name, &errors);
    FUZZ_CHECK(third.has_value() && *third == *again && third->toXml() == twice);
    return 0;
}
