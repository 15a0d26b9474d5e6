#include "commands/ReplaceGraspCommand.h"

#include "document/GraspDocument.h"

namespace prehensile::widgets {

ReplaceGraspCommand::ReplaceGraspCommand(GraspDocument* document, const QString& text, const Grasp& before,
                                         const Grasp& after)
    : DocumentCommand(document, 0, text), before_(before), after_(after)
{
}

void ReplaceGraspCommand::redo()
{
    document_->replaceGrasp(after_);
}

void ReplaceGraspCommand::undoChange()
{
    document_->replaceGrasp(before_);
}

} // namespace prehensile::widgets
