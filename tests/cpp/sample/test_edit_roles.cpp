// Who takes the active role in an edit (edit_roles.h).
#include <gtest/gtest.h>

#include "hitmm/sample/edit_roles.h"

namespace hitmm {
namespace {

TEST(EditRoles, TheTextsSubjectIsTheActivePerson) {
  EXPECT_EQ(text_subject("the second person pushes the first"), 1);
  EXPECT_EQ(text_subject("The first person waves, and the second waves back."), 0);
  EXPECT_EQ(text_subject("Person 2 kicks person 1 with the right leg"), 1);
  EXPECT_EQ(text_subject("two people hug"), -1);
  EXPECT_EQ(text_subject("one person pushes the other"), -1);
  EXPECT_EQ(text_subject("they hug, then the second person steps back"), -1);
}

TEST(EditRoles, PersonTwoActsOnlyWhenTheTextMakesItTheOne) {
  auto r = edit_roles("the second person pushes the first");
  EXPECT_TRUE(r.swap);
  EXPECT_EQ(r.text, "the first person pushes the second");
  EXPECT_TRUE(edit_roles("Person 2 kicks person 1 with the right leg").swap);
  auto pushes = edit_roles("one person pushes the other");
  EXPECT_FALSE(pushes.swap) << "no subject named: person 1 stays the active one, person 2 reacts";
  EXPECT_EQ(pushes.text, "one person pushes the other");
  EXPECT_FALSE(edit_roles("two people hug").swap);
  EXPECT_FALSE(edit_roles("The second person is pushed by the first.").swap) << "passive: the first acts";
  EXPECT_FALSE(edit_roles("the second person blocks a punch from the first and hits back").swap);
  EXPECT_FALSE(edit_roles("the second person is hoisted upright by the right hand of the first").swap);
  EXPECT_TRUE(edit_roles("the first person is hugged by the second").swap);
  EXPECT_TRUE(edit_roles("the second person waves to the first").swap);
  auto reaction = edit_roles("the first person pushes the second, who staggers back");
  EXPECT_FALSE(reaction.swap) << "a reaction: person 2 is regenerated in the passive role";
  EXPECT_EQ(reaction.text, "the first person pushes the second, who staggers back");
}

TEST(EditRoles, SwappingPersonWordsKeepsEverythingElse) {
  EXPECT_EQ(swap_person_words("The Second person hugs the first one."), "The First person hugs the second one.");
  EXPECT_EQ(swap_person_words("person 1 pulls person 2; a second later"), "person 2 pulls person 1; a first later");
  EXPECT_EQ(swap_person_words("two people wave"), "two people wave");
}

}  // namespace
}  // namespace hitmm
