// PointDetail editor: the undo and redo history of a document, apart from what its steps are.
//
// A step is what takes the document back (or forward) over one edit. Undoing one hands the step
// that reverses it to the redo side and redoing one hands it back, so that any interleaving of
// undo and redo returns the document exactly to where it was; a new edit ends what could be
// redone.
#pragma once

#include <utility>
#include <vector>

namespace pointdetail::editor
{

template <typename Step>
class EditHistory
{
public:
  /// An edit was made; `before` takes it back.
  void Record(Step before)
  {
    this->Undone.clear();
    this->Done.push_back(std::move(before));
  }

  /// The edits undone so far can no longer be redone (what they changed is gone).
  void ForgetRedo() { this->Undone.clear(); }
  void Clear()
  {
    this->Done.clear();
    this->Undone.clear();
  }

  bool CanUndo() const { return !this->Done.empty(); }
  bool CanRedo() const { return !this->Undone.empty(); }
  /// The step that takes back the latest edit, or null.
  const Step* Latest() const { return this->Done.empty() ? nullptr : &this->Done.back(); }

  /// Takes back the latest edit: `apply(step)` applies the step and returns the one that
  /// reverses it (what the document was before). False when there is nothing to undo.
  template <typename Apply>
  bool Undo(Apply&& apply)
  {
    return Move(this->Done, this->Undone, apply);
  }
  /// Makes the latest undone edit again, the same way.
  template <typename Apply>
  bool Redo(Apply&& apply)
  {
    return Move(this->Undone, this->Done, apply);
  }

private:
  template <typename Apply>
  static bool Move(std::vector<Step>& from, std::vector<Step>& to, Apply& apply)
  {
    if (from.empty())
    {
      return false;
    }
    Step step = std::move(from.back());
    from.pop_back();
    to.push_back(apply(step));
    return true;
  }

  std::vector<Step> Done;   // oldest first
  std::vector<Step> Undone; // most recently undone last
};

} // namespace pointdetail::editor
