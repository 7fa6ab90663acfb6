#include "boxescommand.h"

#include "annotation/datasetdocument.h"

namespace tandem {

BoxesCommand::BoxesCommand(DatasetDocument* document, int index, std::vector<ImglabBox> before,
    std::vector<ImglabBox> after, const QString& text, std::function<void(int)> show,
    std::function<void(const QString&)> fail)
    : QUndoCommand(text)
    , m_document(document)
    , m_index(index)
    , m_before(std::move(before))
    , m_after(std::move(after))
    , m_show(std::move(show))
    , m_fail(std::move(fail))
{ }

void BoxesCommand::apply(const std::vector<ImglabBox>& boxes)
{
    if (m_show) {
        m_show(m_index); // an undo on another image goes back to that image
    }
    QString error;
    if (!m_document->setBoxes(m_index, boxes, &error)) {
        setObsolete(true);
        if (m_fail) {
            m_fail(error);
        }
    }
}

} // namespace tandem
