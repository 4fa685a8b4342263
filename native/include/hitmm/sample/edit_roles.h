// Who acts in an edit. HiTMM's timeline has an active role (the person who initiates; the
// captions call them "the first person") and a passive one (who reacts). An edit whose text makes
// person 2 the active one ("the second person pushes the first", or any text when only person 2
// is regenerated and the text names no subject) runs with the roles swapped: person 2 takes the
// active role embedding (identity_pe.h's swap) and the text's "first" and "second" trade places,
// so the model reads the prompt the way it was trained. The tokens are not reordered: the
// tokenizer is shared by both persons, so only the roles move.
#pragma once
#include <string>

#include "hitmm/sample/pipeline.h"

namespace hitmm {

// The person the text makes its subject: 0 (first), 1 (second) or -1 (not named: "two people",
// "one person ... the other", "they").
int text_subject(const std::string& text);

struct EditRoles {
  bool swap = false;  // person 2 takes the active role
  std::string text;   // the text as the model reads it ("first" <-> "second" when swapped)
};

// The active person: the text's subject when it names one; otherwise the edited person when only
// one is regenerated; otherwise person 1.
EditRoles edit_roles(const std::string& text, EditPersons persons);

// "first" <-> "second", "1" <-> "2" and "one" <-> "two" after "person", case kept.
std::string swap_person_words(const std::string& text);

}  // namespace hitmm
