#include "trainbowcommand.h"

#include <chrono>
#include <numeric>

#include <QCommandLineParser>

#include "bow/bowtrainer.h"
#include "cliutil.h"

namespace tandem::cli {

namespace {

const char* const usage
    = "Usage: tandem-cli train-bow --dataset FILE --out MODEL.yml [--dictionary-size K]\n"
      "                            [--c 120] [--window 32] [--step 8] [--cell 8] [--patch 24]\n"
      "                            [--pyramid-levels 1|2|3] [--negatives-per-image N]\n"
      "                            [--hard-negative-rounds N] [--seed S]\n";

} // namespace

int runTrainBow(const QStringList& arguments)
{
    BowTrainingOptions o;
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("dataset"),
            QStringLiteral("imglab dataset: its boxes are the positives, windows away from them "
                           "and images without boxes the negatives."),
            QStringLiteral("FILE")},
        {QStringLiteral("out"), QStringLiteral("The model to write (YAML)."),
            QStringLiteral("MODEL")},
        {QStringLiteral("dictionary-size"),
            QStringLiteral("Visual words, k-means' K (default %1).").arg(o.dictionarySize),
            QStringLiteral("K")},
        {QStringLiteral("c"), QStringLiteral("The SVM's C (default 120, the thesis's)."),
            QStringLiteral("C")},
        {QStringLiteral("window"),
            QStringLiteral("Window pixels, N or WxH, multiples of --cell (default %1).")
                .arg(o.geometry.window.width),
            QStringLiteral("N")},
        {QStringLiteral("step"),
            QStringLiteral("Window step of the scan in window pixels, a multiple of --cell "
                           "(default %1).")
                .arg(o.geometry.step),
            QStringLiteral("N")},
        {QStringLiteral("cell"),
            QStringLiteral("Dense SIFT grid spacing in window pixels (default %1, or the "
                           "largest that divides the window and the step).")
                .arg(o.geometry.cell),
            QStringLiteral("N")},
        {QStringLiteral("patch"),
            QStringLiteral("Side of each SIFT descriptor in window pixels (default %1: three "
                           "cells).")
                .arg(o.geometry.patch),
            QStringLiteral("N")},
        {QStringLiteral("pyramid-levels"),
            QStringLiteral("1: one histogram per window; 2: plus its four quadrants'; 3: plus "
                           "those of a 4x4 grid (default %1).")
                .arg(o.geometry.pyramidLevels),
            QStringLiteral("N")},
        {QStringLiteral("negatives-per-image"),
            QStringLiteral("Random negative windows per image (default %1).")
                .arg(o.negativesPerImage),
            QStringLiteral("N")},
        {QStringLiteral("hard-negative-rounds"),
            QStringLiteral("Retrain with the best-scoring false windows this often (default %1).")
                .arg(o.hardNegativeRounds),
            QStringLiteral("N")},
        {QStringLiteral("seed"), QStringLiteral("Seed (default 1): same seed, same model."),
            QStringLiteral("S")},
        {QStringLiteral("help"), QStringLiteral("Show this help.")},
    });
    if (const auto done = parseCommandLine(parser, arguments, "train-bow", usage)) {
        return *done;
    }
    OptionReader read(parser);
    o.dictionarySize = read.integer(QStringLiteral("dictionary-size"), o.dictionarySize, 2, 100000);
    o.c = read.number(QStringLiteral("c"), o.c, 1e-6, 1e9);
    const QString window = parser.value(QStringLiteral("window"));
    if (window.contains(QLatin1Char('x'))) {
        o.geometry.window = read.size(QStringLiteral("window"), o.geometry.window);
    } else {
        const int side = read.integer(QStringLiteral("window"), o.geometry.window.width, 4, 1024);
        o.geometry.window = {side, side};
    }
    o.geometry.step = read.integer(QStringLiteral("step"), o.geometry.step, 1, 1024);
    // Without --cell, a window or step the default cell does not divide (the thesis's
    // --window 80 --step 50) gets the largest cell that divides them all, and without --patch
    // the descriptors keep covering three cells.
    const cv::Size w = o.geometry.window;
    const int fitting = std::gcd(std::gcd(w.width, w.height), o.geometry.step);
    const int cell = w.width % o.geometry.cell == 0 && w.height % o.geometry.cell == 0
            && o.geometry.step % o.geometry.cell == 0
        ? o.geometry.cell
        : fitting;
    const int patch = o.geometry.patch * cell / o.geometry.cell;
    o.geometry.cell = read.integer(QStringLiteral("cell"), cell, 1, 1024);
    o.geometry.patch = read.integer(QStringLiteral("patch"), patch, 1, 4096);
    o.geometry.pyramidLevels
        = read.integer(QStringLiteral("pyramid-levels"), o.geometry.pyramidLevels, 1, 3);
    o.negativesPerImage
        = read.integer(QStringLiteral("negatives-per-image"), o.negativesPerImage, 1, 1000000);
    o.hardNegativeRounds
        = read.integer(QStringLiteral("hard-negative-rounds"), o.hardNegativeRounds, 0, 100);
    o.seed = unsigned(read.number(QStringLiteral("seed"), 1, 0, 4294967295.0));
    if (!read.ok()) {
        err() << "tandem-cli train-bow: " << read.error() << "\n";
        return ExitUsage;
    }
    const QString dataset = parser.value(QStringLiteral("dataset"));
    const QString outFile = parser.value(QStringLiteral("out"));
    if (dataset.isEmpty() || outFile.isEmpty()) {
        err() << "tandem-cli train-bow: --dataset and --out are required\n" << usage;
        return ExitUsage;
    }
    if (parser.positionalArguments().size() > 1) { // the first is the command's name
        err() << "tandem-cli train-bow: unexpected argument '" << parser.positionalArguments().at(1)
              << "'\n"
              << usage;
        return ExitUsage;
    }

    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // One line per phase on stderr, and one every tenth of a long phase.
    QString lastPhase;
    int lastTenth = -1;
    QString error;
    const auto model
        = BowTrainer::train(dataset, o, &error, [&](const QString& phase, int done, int total) {
              const int tenth = total > 0 ? done * 10 / total : 10;
              if (phase != lastPhase || tenth != lastTenth || done == total) {
                  if (phase != lastPhase || tenth != lastTenth) {
                      err() << QStringLiteral("%1: %2/%3, %4 s")
                                   .arg(phase)
                                   .arg(done)
                                   .arg(total)
                                   .arg(seconds(), 0, 'f', 1)
                            << "\n";
                      err().flush();
                  }
                  lastPhase = phase;
                  lastTenth = tenth;
              }
          });
    if (!model) {
        err() << "tandem-cli train-bow: " << error << "\n";
        return ExitFailure;
    }
    if (!model->save(outFile, &error)) {
        err() << "tandem-cli train-bow: " << error << "\n";
        return ExitFailure;
    }
    out() << "wrote " << outFile << ": " << model->vocabularySize() << " words, "
          << model->positives << " positive and " << model->negatives
          << " negative windows, window " << model->geometry.window.width << "x"
          << model->geometry.window.height << ", " << QString::number(seconds(), 'f', 1) << " s\n";
    return ExitOk;
}

} // namespace tandem::cli
