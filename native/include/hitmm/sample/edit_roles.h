// Who acts in an edit. HiTMM's timeline has an active role (the person who initiates; the
// captions call them "the first person") and a passive one (who reacts). An edit whose text makes
// person 2 the one who acts ("the second person pushes the first", "the first person is hugged by
// the second") runs with the persons traded: person 2 first on the timeline and in its own
// canonical frame, the text's "first" and "second" swapped, so the model reads the prompt the way
// it was trained; they trade back after. A text
// that names no subject ("one person pushes the other", "two people hug") keeps the roles: when
// only person 2 is regenerated, it is the one who reacts to person 1 (the reaction a user asks
// for when they keep person 1 and regenerate person 2 from the interaction's caption).
#pragma once
#include <string>

namespace hitmm {

// The person the text makes its subject: 0 (first), 1 (second) or -1 (not named: "two people",
// "one person ... the other", "they").
int text_subject(const std::string& text);

// The person the text makes the one who acts: its subject, unless the text names the other person
// after "by", "from", "of", "as" or "where" ("the second person is pushed by the first": 0);
// -1 when it names no subject.
int text_actor(const std::string& text);

struct EditRoles {
  bool swap = false;  // person 2 takes the active role
  std::string text;   // the text as the model reads it ("first" <-> "second" when swapped)
};

// The active person: text_actor when the text names one, otherwise person 1.
EditRoles edit_roles(const std::string& text);

// "first" <-> "second", "1" <-> "2" and "one" <-> "two" after "person", case kept.
std::string swap_person_words(const std::string& text);

}  // namespace hitmm
