#include "synth_captions.h"

#include <algorithm>
#include <functional>

namespace hitmm::synth {

namespace {

using Template = std::function<std::string(Rng&)>;

std::string side(int s) { return s == kLeft ? "left" : "right"; }

std::vector<Template> handshake(const ClipFacts& f) {
  const bool walked = f.approach;
  return {
      [](Rng& r) { return pick(r, {"One person", "A person"}) + " " + pick(r, {"extends", "holds out", "offers"}) +
                          " the right hand and the other " + pick(r, {"shakes it", "takes it and shakes it"}) + "."; },
      [](Rng& r) { return "Two people " + pick(r, {"greet each other with a handshake", "shake hands", "exchange a handshake"}) + "."; },
      [](Rng& r) { return "The first person " + pick(r, {"reaches out", "offers"}) + " the right hand, and the second " +
                          pick(r, {"grasps it", "takes it", "shakes it"}) + "."; },
      [](Rng& r) { return "Two people shake right hands " + pick(r, {"briefly", "warmly", "firmly", "politely"}) + "."; },
      [walked](Rng& r) {
        return walked ? pick(r, {"Someone", "A person"}) + " " + pick(r, {"walks up to", "approaches"}) +
                            " another person and they shake hands."
                      : "Two people standing face to face shake hands " + pick(r, {"for a moment", "and let go"}) + ".";
      },
      [](Rng&) { return std::string("One person offers a handshake, and the other accepts it after a moment."); },
  };
}

std::vector<Template> hug(const ClipFacts& f) {
  const bool walked = f.approach;
  return {
      [](Rng& r) { return "Two people " + pick(r, {"hug each other", "embrace", "give each other a hug"}) + "."; },
      [](Rng& r) { return "One person opens " + pick(r, {"the", "both"}) + " arms and the other " +
                          pick(r, {"joins the hug", "hugs back", "returns the hug"}) + "."; },
      [](Rng& r) { return "The first person wraps both arms around the second, who " + pick(r, {"hugs back", "returns the embrace"}) + "."; },
      [](Rng& r) { return "Two people embrace " + pick(r, {"warmly", "tightly", "gently"}) + pick(r, {" and sway a little", "", " for a while"}) + "."; },
      [walked](Rng& r) {
        return walked ? pick(r, {"One person", "Someone"}) + " walks up to the other and they hug."
                      : "Two friends standing close " + pick(r, {"share a hug", "hug"}) + ".";
      },
  };
}

std::vector<Template> wave(const ClipFacts& f) {
  const std::string a = side(f.hand), b = side(f.other_hand);
  return {
      [a](Rng& r) { return "One person waves with the " + a + " hand, and the other " + pick(r, {"waves back", "waves in return"}) + "."; },
      [a, b](Rng& r) { return "The first person " + pick(r, {"raises the " + a + " hand and waves", "waves the " + a + " hand"}) +
                              ", and the second waves back with the " + b + " hand."; },
      [a](Rng& r) { return "Two people wave at each other" + pick(r, {"; the first uses the ", ", the first one with the "}) + a + " hand."; },
      [a](Rng& r) { return "A person greets another " + pick(r, {"from a distance ", ""}) + "by waving the " + a +
                           " hand, and the other waves " + pick(r, {"in return", "back"}) + "."; },
      [a](Rng& r) { return "Someone waves the " + a + " hand at a person, who " + pick(r, {"notices and waves back", "waves back"}) + "."; },
  };
}

std::vector<Template> high_five(const ClipFacts& f) {
  const std::string a = side(f.hand), b = side(f.other_hand);
  const std::string both = f.hand == f.other_hand ? "their " + a + " hands" : "the first using the " + a + " hand and the second the " + b;
  return {
      [a](Rng& r) { return "One person raises the " + a + " hand and the other " + pick(r, {"gives a high five", "high-fives it", "slaps it"}) + "."; },
      [both](Rng& r) { return "Two people give each other a high five " + pick(r, {"with ", "using "}) + both + "."; },
      [a](Rng& r) { return "The first person holds up the " + a + " hand, and the second " + pick(r, {"slaps it", "high-fives it"}) + "."; },
      [a](Rng& r) { return "Two people " + pick(r, {"high-five", "clap hands high"}) + ", the first with the " + a + " hand."; },
      [a](Rng& r) { return "A person lifts the " + a + " palm and another person " + pick(r, {"high-fives it", "claps it"}) + "."; },
  };
}

std::vector<Template> fist_bump(const ClipFacts& f) {
  const std::string a = side(f.hand), b = side(f.other_hand);
  return {
      [a](Rng& r) { return "One person holds out the " + a + " fist and the other " + pick(r, {"bumps it", "bumps it with a fist"}) + "."; },
      [a](Rng& r) { return "Two people bump fists" + pick(r, {"; the first uses the ", ", the first with the "}) + a + " hand."; },
      [a, b](Rng&) { return "The first person extends the " + a + " fist, and the second bumps it with the " + b + " fist."; },
      [a](Rng& r) { return "Two people greet each other with a fist bump, the first " + pick(r, {"using", "with"}) + " the " + a + " hand."; },
      [a](Rng& r) { return "Someone offers a fist bump with the " + a + " hand, and the other person " + pick(r, {"returns it", "answers it"}) + "."; },
  };
}

std::vector<Template> bow(const ClipFacts& f) {
  const std::string hands = f.variant == 1 ? " with hands clasped in front" : "";
  return {
      [](Rng& r) { return "Two people bow to each other" + pick(r, {"", " politely", " respectfully"}) + "."; },
      [](Rng& r) { return "One person bows, and the other " + pick(r, {"bows back", "returns the bow"}) + "."; },
      [](Rng& r) { return "The first person bows " + pick(r, {"deeply", "politely", "slowly"}) + ", and the second returns the bow."; },
      [hands](Rng& r) { return "Two people standing face to face bow " + pick(r, {"politely", "respectfully"}) + hands + "."; },
      [](Rng& r) { return "A person bends forward in a bow, and the other person " + pick(r, {"answers with a bow", "bows as well"}) + "."; },
  };
}

std::vector<Template> push(const ClipFacts& f) {
  const std::string how = f.variant == 1 ? " with the " + side(f.hand) + " hand" : " with both hands";
  return {
      [how](Rng& r) { return "One person pushes the other" + how + ", and the other " + pick(r, {"staggers backward", "stumbles back"}) + "."; },
      [how](Rng& r) { return "The first person " + pick(r, {"shoves", "pushes"}) + " the second" + how + ", and the second stumbles back."; },
      [how](Rng& r) { return "Someone pushes another person in the chest" + how + " and the person " + pick(r, {"steps back to keep balance", "staggers back"}) + "."; },
      [how](Rng& r) { return "Two people face each other; one pushes the other away" + how + pick(r, {".", " and the other stumbles."}); },
      [how](Rng& r) { return "One person " + pick(r, {"suddenly", "hard"}) + " pushes the other" + how + ", making them stagger back."; },
  };
}

std::vector<Template> punch(const ClipFacts& f) {
  const std::string a = side(f.hand);
  static const char* const react[] = {"blocks it with a raised arm", "leans back to avoid it", "leans aside to avoid it",
                                      "ducks under it"};
  const std::string how = react[f.variant];
  const std::string short_how = f.variant == 0 ? "blocks" : "dodges";
  return {
      [a, short_how](Rng&) { return "One person throws a punch with the " + a + " hand, and the other " + short_how + " it."; },
      [a, how](Rng& r) { return "The first person punches at the second with the " + a + " fist, and the second " + how + pick(r, {".", " in time."}); },
      [a, short_how](Rng& r) { return "Someone swings a " + a + " punch at another person, who " + short_how + " the " + pick(r, {"blow", "hit"}) + "."; },
      [a, short_how](Rng& r) { return "Two people " + pick(r, {"spar", "fight"}) + ": one punches with the " + a + " hand and the other " + short_how + " it."; },
      [a, how](Rng&) { return "A person attacks with a " + a + " punch, and the other person " + how + "."; },
  };
}

std::vector<Template> kick(const ClipFacts& f) {
  const std::string l = side(f.leg);
  return {
      [l](Rng& r) { return "One person kicks with the " + l + " leg, and the other " + pick(r, {"steps back", "backs away"}) + "."; },
      [l](Rng& r) { return "The first person kicks at the second with the " + l + " foot, and the second " + pick(r, {"backs away", "retreats"}) + "."; },
      [l](Rng&) { return "Someone throws a " + l + " kick at another person, who retreats to avoid it."; },
      [l](Rng& r) { return "Two people face each other; one kicks " + pick(r, {"with the ", "forward with the "}) + l + " leg and the other moves back."; },
      [l](Rng&) { return "A person lifts the " + l + " leg and kicks forward, and the other person steps backward."; },
  };
}

std::vector<Template> pull(const ClipFacts& f) {
  const std::string a = side(f.hand);
  return {
      [a](Rng& r) { return "One person takes the other's hand with the " + a + " hand and " + pick(r, {"pulls them along", "pulls them forward"}) + "."; },
      [a](Rng& r) { return "The first person grabs the second by the hand with the " + a + " hand and pulls, and the second " + pick(r, {"follows", "is dragged along"}) + "."; },
      [a](Rng&) { return "Someone holds another person's hand in the " + a + " hand and drags them forward while walking backward."; },
      [a](Rng&) { return "Two people hold hands; the first pulls the second with the " + a + " hand."; },
      [a](Rng& r) { return "A person pulls the other by the hand using the " + a + " hand, and the other " + pick(r, {"reluctantly follows", "follows"}) + "."; },
  };
}

std::vector<Template> walk_toward(const ClipFacts& f) {
  const std::string nod = f.variant == 1 ? " and nod" : "";
  return {
      [nod](Rng&) { return "Two people walk toward each other and stop face to face" + nod + "."; },
      [](Rng& r) { return "One person walks toward the other, who also " + pick(r, {"approaches", "walks closer"}) + ", and they stop facing each other."; },
      [](Rng&) { return std::string("The first person walks forward, the second walks toward the first, and they meet face to face."); },
      [nod](Rng& r) { return "Two people approach each other and stop " + pick(r, {"close together", "in front of each other"}) + nod + "."; },
      [](Rng& r) { return "Two people walk up to each other and " + pick(r, {"come to a stop", "stop"}) + "."; },
  };
}

std::vector<Template> give(const ClipFacts& f) {
  const std::string a = side(f.hand), b = side(f.other_hand);
  return {
      [a](Rng& r) { return "One person hands " + pick(r, {"an object", "something", "an item"}) + " to the other with the " + a + " hand."; },
      [a](Rng& r) { return "The first person holds out something in the " + a + " hand, and the second " + pick(r, {"takes it", "receives it"}) + "."; },
      [a, b](Rng& r) { return "Someone gives " + pick(r, {"an item", "an object"}) + " to another person using the " + a + " hand, and the person takes it with the " + b + " hand."; },
      [a](Rng&) { return "Two people exchange an object: the first hands it over with the " + a + " hand and the second receives it."; },
      [a](Rng& r) { return "A person passes something to the other with the " + a + " hand, and the other " + pick(r, {"accepts it", "takes it"}) + "."; },
  };
}

std::vector<Template> dance(const ClipFacts& f) {
  const std::string dir = f.turn > 0 ? "counterclockwise" : "clockwise";
  return {
      [dir](Rng&) { return "Two people hold hands and turn around together " + dir + "."; },
      [dir](Rng& r) { return "One person takes both hands of the other and they dance, " + pick(r, {"turning ", "circling "}) + dir + "."; },
      [dir](Rng&) { return "The first person and the second hold both hands and spin " + dir + " in a dance."; },
      [dir](Rng& r) { return "Two people dance holding hands, " + pick(r, {"circling ", "going round "}) + dir + "."; },
      [dir](Rng&) { return "Holding each other's hands, two people turn in a circle " + dir + "."; },
  };
}

std::vector<Template> chase(const ClipFacts& f) {
  const std::string turn = f.variant == 1 ? "turns and " : "";
  return {
      [](Rng& r) { return "One person " + pick(r, {"runs after", "chases"}) + " the other."; },
      [](Rng& r) { return "The first person chases the second, who " + pick(r, {"runs away", "flees"}) + "."; },
      [turn](Rng&) { return "Someone chases another person, who " + turn + "runs off."; },
      [](Rng&) { return std::string("Two people run: one chases and the other runs away."); },
      [turn](Rng& r) { return "A person runs toward another person, who " + turn + pick(r, {"runs off to escape", "flees"}) + "."; },
  };
}

std::vector<Template> pat_shoulder(const ClipFacts& f) {
  const std::string a = side(f.hand);
  return {
      [a](Rng& r) { return "One person pats the other on the shoulder with the " + a + " hand " + pick(r, {"to comfort them", "to console them"}) + "."; },
      [a](Rng&) { return "The first person puts the " + a + " hand on the second's shoulder and pats it, and the second looks up."; },
      [a](Rng&) { return "Someone comforts a sad person by patting their shoulder with the " + a + " hand."; },
      [a](Rng& r) { return "Two people stand close; one " + pick(r, {"gently ", ""}) + "pats the other's shoulder with the " + a + " hand."; },
      [a](Rng&) { return "A person consoles the other, tapping the other's shoulder with the " + a + " hand."; },
  };
}

std::vector<Template> point(const ClipFacts& f) {
  const std::string a = side(f.hand), dir = f.turn > 0 ? "left" : "right";
  return {
      [a, dir](Rng& r) { return "One person points to the " + dir + " with the " + a + " hand, and the other " + pick(r, {"turns to look", "looks there"}) + "."; },
      [a](Rng& r) { return "The first person points " + pick(r, {"somewhere", "into the distance"}) + " with the " + a + " hand, and the second looks in that direction."; },
      [a, dir](Rng&) { return "Someone raises the " + a + " arm and points to the " + dir + ", and the other person turns to see."; },
      [a](Rng&) { return "Two people stand facing each other; one points with the " + a + " hand and the other looks where it points."; },
      [a, dir](Rng&) { return "A person points off to the " + dir + " using the " + a + " hand, and the other follows the gesture."; },
  };
}

std::vector<Template> templates(const ClipFacts& f) {
  const std::string& k = f.kind;
  if (k == "handshake") return handshake(f);
  if (k == "hug") return hug(f);
  if (k == "wave") return wave(f);
  if (k == "high_five") return high_five(f);
  if (k == "fist_bump") return fist_bump(f);
  if (k == "bow") return bow(f);
  if (k == "push") return push(f);
  if (k == "punch") return punch(f);
  if (k == "kick") return kick(f);
  if (k == "pull") return pull(f);
  if (k == "walk_toward") return walk_toward(f);
  if (k == "give") return give(f);
  if (k == "dance") return dance(f);
  if (k == "chase") return chase(f);
  if (k == "pat_shoulder") return pat_shoulder(f);
  return point(f);
}

}  // namespace

std::string side_word(const ClipFacts& f) {
  if (f.kind == "kick") return side(f.leg);
  if (f.kind == "push") return f.variant == 1 ? side(f.hand) : "";
  if (f.kind == "handshake") return "";
  return f.hand >= 0 ? side(f.hand) : "";
}

std::vector<std::string> make_captions(const ClipFacts& facts, Rng& rng) {
  std::vector<Template> pool = templates(facts);
  std::vector<size_t> order(pool.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng() % (i + 1)]);
  std::vector<std::string> out;
  for (size_t i = 0; i < order.size() && out.size() < 3; ++i) {
    std::string c = pool[order[i]](rng);
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

}  // namespace hitmm::synth
