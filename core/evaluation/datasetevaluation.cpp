#include "evaluation/datasetevaluation.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include <QFile>

#include "annotation/imglabdataset.h"
#include "detection/detectionformat.h"
#include "detection/detector.h"
#include "evaluation/cascadeevaluation.h"

namespace tandem {

FrameOutcome matchFrame(const std::optional<cv::Rect>& detection,
    const std::vector<cv::Rect>& boxes, const std::vector<cv::Rect>& ignored, double minIou)
{
    FrameOutcome o;
    const int counted = int(boxes.size());
    if (!detection) {
        o.falseNegatives = counted;
        o.trueNegative = counted == 0;
        return o;
    }
    // The project's matcher, with the frame's one detection: it finds at most one box here
    // (two boxes it overlaps both by half would each claim it, but it is one detection).
    const FrameMatch m = matchDetections(boxes, {*detection}, minIou);
    for (const double iou : m.bestIou) {
        o.iou = std::max(o.iou, iou);
    }
    o.truePositives = m.found > 0 ? 1 : 0;
    o.falseNegatives = counted - o.truePositives;
    if (o.truePositives == 0) {
        o.onIgnored = matchDetections(ignored, {*detection}, minIou).found > 0;
        o.falsePositives = o.onIgnored ? 0 : 1;
    }
    return o;
}

QString outcomeName(const FrameOutcome& o)
{
    if (o.trueNegative) {
        return QStringLiteral("tn");
    }
    QStringList parts;
    if (o.truePositives > 0) {
        parts << QStringLiteral("tp");
    }
    if (o.falsePositives > 0) {
        parts << QStringLiteral("fp");
    }
    if (o.falseNegatives > 0) {
        parts << QStringLiteral("fn");
    }
    return parts.isEmpty() ? QStringLiteral("ignored") : parts.join(QLatin1Char('+'));
}

void DetectionCounts::add(const FrameOutcome& o)
{
    ++frames;
    truePositives += o.truePositives;
    falsePositives += o.falsePositives;
    falseNegatives += o.falseNegatives;
    trueNegatives += o.trueNegative ? 1 : 0;
}

double DetectionCounts::precision() const
{
    const int claimed = truePositives + falsePositives;
    return claimed > 0 ? double(truePositives) / claimed : 1.0;
}

double DetectionCounts::recall() const
{
    const int boxes = truePositives + falseNegatives;
    return boxes > 0 ? double(truePositives) / boxes : 1.0;
}

double DetectionCounts::fMeasure() const
{
    const double p = precision();
    const double r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

std::vector<int> DatasetScore::errorFrames() const
{
    std::vector<int> frames;
    for (int i = 0; i < int(outcomes.size()); ++i) {
        if (outcomes[size_t(i)].isError()) {
            frames.push_back(i);
        }
    }
    return frames;
}

int DatasetScore::nextError(int fromIndex) const
{
    for (int i = std::max(0, fromIndex + 1); i < int(outcomes.size()); ++i) {
        if (outcomes[size_t(i)].isError()) {
            return i;
        }
    }
    return -1;
}

DatasetEvaluation::DatasetEvaluation(std::vector<TruthFrame> truth,
    std::vector<FrameDetection> detections, QStringList cascadeNames,
    std::vector<CascadeRole> roles, DatasetEvaluationOptions options)
    : m_truth(std::move(truth))
    , m_detections(std::move(detections))
    , m_cascadeNames(std::move(cascadeNames))
    , m_roles(std::move(roles))
    , m_options(options)
{
    m_detections.resize(m_truth.size());
}

std::optional<DatasetEvaluation> DatasetEvaluation::run(const QString& datasetPath,
    CascadeBank bank, const DatasetEvaluationOptions& options, QString* error,
    const Progress& progress, const std::atomic<bool>* cancel)
{
    if (bank.isEmpty() && !bank.errors().empty()) {
        *error = bank.errorString();
        return std::nullopt;
    }
    return run(datasetPath, std::make_unique<CascadeKind>(std::move(bank)), options, error,
        progress, cancel);
}

std::optional<DatasetEvaluation> DatasetEvaluation::run(const QString& datasetPath,
    std::unique_ptr<DetectorKind> kind, const DatasetEvaluationOptions& options, QString* error,
    const Progress& progress, const std::atomic<bool>* cancel)
{
    error->clear();
    const std::optional<ImglabDataset> dataset = ImglabDataset::load(datasetPath, error);
    if (!dataset) {
        return std::nullopt;
    }
    if (!kind || kind->size() == 0) {
        *error = QStringLiteral("no cascade to evaluate");
        return std::nullopt;
    }
    std::vector<TruthFrame> truth;
    truth.reserve(dataset->images.size());
    for (const ImglabImage& image : dataset->images) {
        TruthFrame t;
        t.file = image.file;
        t.path = ImglabDataset::resolve(datasetPath, image.file);
        for (const ImglabBox& box : image.boxes) {
            (box.ignore ? t.ignored : t.boxes).push_back(box.rect);
        }
        truth.push_back(std::move(t));
    }
    const QStringList names = kind->names();
    std::vector<CascadeRole> roles;
    for (int i = 0; i < kind->size(); ++i) {
        roles.push_back(kind->info(i).role);
    }

    Detector detector(std::move(kind), options.search, options.decision);
    detector.reset();
    std::vector<FrameDetection> detections;
    detections.reserve(truth.size());
    const int total = int(truth.size());
    for (int i = 0; i < total; ++i) {
        if (cancel && cancel->load()) {
            return std::nullopt;
        }
        const TruthFrame& t = truth[size_t(i)];
        const cv::Mat image = cv::imread(QFile::encodeName(t.path).toStdString(), cv::IMREAD_COLOR);
        if (image.empty()) {
            *error = QStringLiteral("%1: cannot be read (image %2 of %3)")
                         .arg(t.path)
                         .arg(i + 1)
                         .arg(datasetPath);
            return std::nullopt;
        }
        detections.push_back(detector.detect(image));
        if (progress) {
            progress(i + 1, total);
        }
    }
    return DatasetEvaluation(
        std::move(truth), std::move(detections), names, std::move(roles), options);
}

std::vector<CascadeVote> DatasetEvaluation::votesOf(const FrameDetection& frame) const
{
    std::vector<CascadeVote> votes;
    votes.reserve(frame.cascades.size());
    for (size_t i = 0; i < frame.cascades.size(); ++i) {
        const CascadeDetection& c = frame.cascades[i];
        votes.push_back(
            {c.neighbours, c.representative, i < m_roles.size() ? m_roles[i] : CascadeRole::Other});
    }
    return votes;
}

std::vector<Decision> DatasetEvaluation::redecide(const DecisionOptions& decision) const
{
    DecisionMaker maker(decision);
    std::vector<Decision> decisions;
    decisions.reserve(m_detections.size());
    for (const FrameDetection& frame : m_detections) {
        decisions.push_back(maker.decide(votesOf(frame)));
    }
    return decisions;
}

DatasetScore DatasetEvaluation::score(const DecisionOptions& decision) const
{
    DatasetScore s;
    s.decision = decision;
    s.decisions = redecide(decision);
    s.perCascade.resize(size_t(m_cascadeNames.size()));
    s.outcomes.reserve(m_truth.size());
    for (size_t i = 0; i < m_truth.size(); ++i) {
        const TruthFrame& t = m_truth[i];
        const Decision& d = s.decisions[i];
        const std::optional<cv::Rect> window = d.hit ? d.location : std::nullopt;
        s.outcomes.push_back(matchFrame(window, t.boxes, t.ignored, m_options.minIou));
        s.counts.add(s.outcomes.back());
        const FrameDetection& frame = m_detections[i];
        for (size_t k = 0; k < s.perCascade.size(); ++k) {
            std::optional<cv::Rect> own;
            if (k < frame.cascades.size()
                && frame.cascades[k].neighbours > decision.minNeighbours) {
                own = frame.cascades[k].representative;
            }
            s.perCascade[k].add(matchFrame(own, t.boxes, t.ignored, m_options.minIou));
        }
    }
    return s;
}

std::vector<SweepPoint> DatasetEvaluation::sweepMinNeighbours(
    int from, int to, const DecisionOptions& base) const
{
    std::vector<SweepPoint> points;
    for (int n = from; n <= to; ++n) {
        DecisionOptions o = base;
        o.minNeighbours = n;
        points.push_back({n, o.minPercentage, score(o).counts});
    }
    return points;
}

std::vector<SweepPoint> DatasetEvaluation::sweepMinPercentage(
    const std::vector<double>& percentages, const DecisionOptions& base) const
{
    std::vector<SweepPoint> points;
    for (const double p : percentages) {
        DecisionOptions o = base;
        o.minPercentage = p;
        points.push_back({o.minNeighbours, p, score(o).counts});
    }
    return points;
}

int DatasetEvaluation::maxNeighbours() const
{
    int most = 0;
    for (const FrameDetection& frame : m_detections) {
        for (const CascadeDetection& c : frame.cascades) {
            most = std::max(most, c.neighbours);
        }
    }
    return most;
}

double DatasetEvaluation::msPerFrame() const
{
    if (m_detections.empty()) {
        return 0.0;
    }
    double sum = 0;
    for (const FrameDetection& frame : m_detections) {
        sum += frame.detectMs;
    }
    return sum / double(m_detections.size());
}

QString datasetEvaluationCsv(const DatasetEvaluation& evaluation, const DatasetScore& score)
{
    QString csv = QStringLiteral("index,image,boxes,ignored,hit,cascade,x,y,width,height,iou,"
                                 "outcome\n");
    const QStringList& names = evaluation.cascadeNames();
    for (int i = 0; i < evaluation.frameCount(); ++i) {
        const TruthFrame& t = evaluation.truth()[size_t(i)];
        const Decision& d = score.decisions[size_t(i)];
        const FrameOutcome& o = score.outcomes[size_t(i)];
        QString hit = QStringLiteral("0,,,,,,");
        if (d.hit && d.location) {
            const cv::Rect& r = *d.location;
            hit = QStringLiteral("1,%1,%2,%3,%4,%5,%6")
                      .arg(csvField(names.value(d.selected)))
                      .arg(r.x)
                      .arg(r.y)
                      .arg(r.width)
                      .arg(r.height)
                      .arg(o.iou, 0, 'f', 3);
        }
        csv += QStringLiteral("%1,%2,%3,%4,%5,%6\n")
                   .arg(i)
                   .arg(csvField(t.file))
                   .arg(t.boxes.size())
                   .arg(t.ignored.size())
                   .arg(hit, outcomeName(o));
    }
    return csv;
}

} // namespace tandem
