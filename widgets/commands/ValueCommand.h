#pragma once

#include "commands/DocumentCommand.h"
#include "document/GraspRef.h"

#include <functional>
#include <utility>

namespace prehensile::widgets {

/// Sets one value of the grasp: the object pose, a finger base, a joint, a link length, a
/// contact, a name, the outline (the factories in ValueCommands.h say which). One class for all
/// of them, after Tiled's ChangeValue: commands of one gesture (the same serial) on the same value
/// merge into one undo step, and a command whose value ends where it began is obsolete, so
/// QUndoStack drops it: a slider or a drag taken back to its start leaves no undo step and no
/// modified mark.
///
/// `kind` and `target` name the value: commands merge only when both are equal, and each kind has
/// one Value type. `apply` sets the value through the document's setter. `movesSupport` says
/// whether a change from before to after moves what the fingers rest on; such a change re-places
/// the fingers when "Keep fingers on the object" is on (DocumentCommand::redoKeepingClosed).
template <typename Value> class ValueCommand final : public DocumentCommand {
public:
    using Apply = std::function<void(GraspDocument&, const Value&)>;
    using MovesSupport = bool (*)(const Value& before, const Value& after);

    ValueCommand(GraspDocument* document, CommandId kind, const GraspRef& target, const QString& text, Value before,
                 Value after, Apply apply, MovesSupport movesSupport, int serial)
        : DocumentCommand(document, serial, text), kind_(kind), target_(target), before_(std::move(before)),
          after_(std::move(after)), apply_(std::move(apply)), movesSupport_(movesSupport)
    {
        setObsolete(before_ == after_);
    }

    int id() const override { return static_cast<int>(kind_); }

    bool mergeWith(const QUndoCommand* other) override
    {
        if (!sameGesture(other)) {
            return false;
        }
        const auto* o = dynamic_cast<const ValueCommand*>(other);
        if (o == nullptr || !(o->target_ == target_)) {
            return false;
        }
        after_ = o->after_;
        mergeKeptFingers(*o);
        if (before_ == after_) {
            // Back where the gesture began: the document goes back to exactly its state before the
            // gesture (the fingers too, which keepFingersClosed may have left a rounding apart; and
            // the value, which QUndoStack does not redo for a command obsolete when pushed), and the
            // stack drops the command.
            undoChange();
            setObsolete(true);
        }
        return true;
    }

    void redo() override
    {
        if (movesSupport_ != nullptr && movesSupport_(before_, after_)) {
            redoKeepingClosed([this] { apply_(*document_, after_); });
        } else {
            apply_(*document_, after_);
        }
    }

    const Value& before() const { return before_; }
    const Value& after() const { return after_; }

protected:
    void undoChange() override
    {
        undoKeepingClosed([this] { apply_(*document_, before_); });
    }

private:
    CommandId kind_;
    GraspRef target_;
    Value before_;
    Value after_;
    Apply apply_;
    MovesSupport movesSupport_;
};

} // namespace prehensile::widgets
