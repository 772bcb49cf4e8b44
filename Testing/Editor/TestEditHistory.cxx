#include "EditHistory.h"

#include <gtest/gtest.h>

#include <string>

using pointdetail::editor::EditHistory;

namespace
{
// a document whose whole state is a string; a step is the state to go back to
struct Document
{
  std::string Text;
  EditHistory<std::string> History;

  void Edit(const std::string& text)
  {
    this->History.Record(this->Text);
    this->Text = text;
  }
  std::string Swap(const std::string& step)
  {
    std::string reverse = this->Text;
    this->Text = step;
    return reverse;
  }
  bool Undo()
  {
    return this->History.Undo([this](const std::string& s) { return this->Swap(s); });
  }
  bool Redo()
  {
    return this->History.Redo([this](const std::string& s) { return this->Swap(s); });
  }
};
} // namespace

TEST(EditHistory, UndoAndRedoInAnyOrderReturnExactlyToEachState)
{
  Document document;
  document.Edit("a");
  document.Edit("ab");
  document.Edit("abc");
  ASSERT_TRUE(document.Undo());
  EXPECT_EQ(document.Text, "ab");
  ASSERT_TRUE(document.Undo());
  EXPECT_EQ(document.Text, "a");
  ASSERT_TRUE(document.Redo());
  EXPECT_EQ(document.Text, "ab");
  ASSERT_TRUE(document.Undo());
  ASSERT_TRUE(document.Undo());
  EXPECT_EQ(document.Text, "");
  EXPECT_FALSE(document.History.CanUndo());
  EXPECT_FALSE(document.Undo());
  EXPECT_EQ(document.Text, "");
  for (const char* expected : { "a", "ab", "abc" })
  {
    ASSERT_TRUE(document.Redo());
    EXPECT_EQ(document.Text, expected);
  }
  EXPECT_FALSE(document.History.CanRedo());
  EXPECT_FALSE(document.Redo());
  EXPECT_EQ(document.Text, "abc");
}

TEST(EditHistory, ANewEditEndsWhatCouldBeRedone)
{
  Document document;
  document.Edit("a");
  document.Edit("ab");
  ASSERT_TRUE(document.Undo());
  EXPECT_TRUE(document.History.CanRedo());
  document.Edit("ax");
  EXPECT_FALSE(document.History.CanRedo());
  ASSERT_TRUE(document.Undo());
  EXPECT_EQ(document.Text, "a");
  ASSERT_TRUE(document.Redo());
  EXPECT_EQ(document.Text, "ax");
}

TEST(EditHistory, TheLatestStepIsTheOneAnUndoApplies)
{
  Document document;
  EXPECT_EQ(document.History.Latest(), nullptr);
  document.Edit("a");
  document.Edit("ab");
  ASSERT_NE(document.History.Latest(), nullptr);
  EXPECT_EQ(*document.History.Latest(), "a");
  document.Undo();
  EXPECT_EQ(*document.History.Latest(), "");
  document.History.ForgetRedo();
  EXPECT_FALSE(document.History.CanRedo());
  EXPECT_TRUE(document.History.CanUndo());
  document.History.Clear();
  EXPECT_FALSE(document.History.CanUndo());
  EXPECT_EQ(document.History.Latest(), nullptr);
}
