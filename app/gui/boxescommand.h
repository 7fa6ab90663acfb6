#pragma once

#include <functional>
#include <vector>

#include <QUndoCommand>

#include "annotation/imglabdataset.h"

namespace tandem {

class DatasetDocument;

/**
 * @brief One edit of one image's boxes (draw, move, resize, delete, label, ignore, copy,
 *        accept a proposal) for the editor's QUndoStack: redo gives the image the boxes after,
 *        undo the boxes before, each through DatasetDocument::setBoxes() (so journalled), after
 *        showing that image.
 *
 * When the document refuses (its journal cannot be written) the command reports it and becomes
 * obsolete: the stack drops it, and nothing changed.
 */
class BoxesCommand : public QUndoCommand
{
public:
    BoxesCommand(DatasetDocument* document, int index, std::vector<ImglabBox> before,
        std::vector<ImglabBox> after, const QString& text, std::function<void(int)> show,
        std::function<void(const QString&)> fail);

    void undo() override { apply(m_before); }
    void redo() override { apply(m_after); }

    int index() const { return m_index; }

private:
    void apply(const std::vector<ImglabBox>& boxes);

    DatasetDocument* m_document;
    int m_index;
    std::vector<ImglabBox> m_before;
    std::vector<ImglabBox> m_after;
    std::function<void(int)> m_show;
    std::function<void(const QString&)> m_fail;
};

} // namespace tandem
