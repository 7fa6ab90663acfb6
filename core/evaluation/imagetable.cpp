#include "evaluation/imagetable.h"

#include "detection/detectorfactory.h"
#include "detection/detectionformat.h"
#include "detection/detector.h"
#include "video/imagefoldersource.h"

namespace tandem {

bool runImageTable(const DetectorSpec& spec, const QStringList& images, const SearchOptions& search,
    const DecisionOptions& decision, ImageTable* table, QString* error,
    const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel)
{
    table->cascades.clear();
    table->rows.clear();
    QStringList errors;
    std::unique_ptr<DetectorKind> kind = loadDetectorKind(spec, &errors);
    if (!kind) {
        *error = errors.join(QLatin1Char('\n'));
        return false;
    }
    table->cascades = kind->names();
    Detector detector(std::move(kind), search, decision);
    const int total = int(images.size());
    for (int i = 0; i < total; ++i) {
        if (cancel && cancel->load()) {
            error->clear();
            return false;
        }
        ImageTableRow row;
        row.path = images[i];
        // The folder source's reader, for its messages on a missing or undecodable file.
        ImageFolderSource source({images[i]});
        Frame frame;
        if (source.read(frame)) {
            detector.reset();
            const FrameDetection d = detector.detect(frame.image);
            for (const CascadeDetection& c : d.cascades) {
                row.neighbours.push_back(c.neighbours);
                row.rawHits.push_back(int(c.rawHits.size()));
            }
            row.decision = d.decision;
            row.detectMs = d.detectMs;
        } else {
            row.error = source.errorString();
        }
        table->rows.push_back(row);
        if (progress) {
            progress(i + 1, total);
        }
    }
    return true;
}

QString ImageTable::csv() const
{
    QString s = QStringLiteral("image,file");
    for (const QString& name : cascades) {
        s += QLatin1Char(',') + csvField(name);
    }
    s += QStringLiteral(",selected,hit,view_class,error\n");
    int image = 0;
    for (const ImageTableRow& r : rows) {
        s += QString::number(++image) + QLatin1Char(',') + csvField(r.path);
        for (int k = 0; k < int(cascades.size()); ++k) {
            s += QLatin1Char(',');
            if (size_t(k) < r.neighbours.size()) {
                s += QString::number(r.neighbours[size_t(k)]);
            }
        }
        const bool read = r.error.isEmpty();
        const Decision& d = r.decision;
        s += QLatin1Char(',')
            + (read && d.selected >= 0 ? csvField(cascades.value(d.selected)) : QString());
        s += QLatin1Char(',') + (read ? QString::number(d.hit ? 1 : 0) : QString());
        s += QLatin1Char(',') + (read ? viewClassName(d.viewClass) : QString());
        s += QLatin1Char(',') + csvField(r.error) + QLatin1Char('\n');
    }
    return s;
}

} // namespace tandem
