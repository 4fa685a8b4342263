#include "synth_captions.h"

#include <algorithm>
#include <cctype>

#include "synth_caption_tables.h"

namespace hitmm::synth {

namespace {

// How one caption names the two persons (see the slots in synth_caption_tables.h).
struct Cast {
  const char *A, *B, *A2, *B2, *Ao, *Bo, *Ap, *Bp, *AB, *PB, *PA, *Bs;
};

const std::vector<Cast>& training_casts() {
  static const std::vector<Cast> casts = {
      {"one person", "the other", "the first", "the other", "the first", "the other", "the first person's",
       "the other's", "two people", "one person", "the other", "the other"},
      {"the first person", "the second person", "the first", "the second", "the first", "the second",
       "the first person's", "the second person's", "two people", "the second person", "the first", "the second person"},
      {"a man", "a woman", "he", "she", "him", "her", "his", "her", "a man and a woman", "a woman", "a man", "a woman"},
      {"a woman", "a man", "she", "he", "her", "him", "her", "his", "a woman and a man", "a man", "a woman", "a man"},
      {"one friend", "the other", "the first friend", "the other friend", "the first friend", "the other friend",
       "the first friend's", "the other friend's", "two friends", "one friend", "the other", "the other"},
      {"one colleague", "another", "the first colleague", "the other colleague", "the first colleague",
       "the other colleague", "the first colleague's", "the other colleague's", "two colleagues", "one colleague",
       "another", "another"},
      {"someone", "another person", "the first", "the other person", "the first", "the other person",
       "the first person's", "the other person's", "two people", "someone", "another person", "another person"},
      {"he", "her", "he", "she", "him", "her", "his", "her", "they", "she", "him", "she"},
      {"she", "him", "she", "he", "her", "him", "her", "his", "they", "he", "her", "he"},
  };
  return casts;
}

const std::vector<Cast>& heldout_casts() {
  static const std::vector<Cast> casts = {
      {"a boy", "a girl", "the boy", "the girl", "the boy", "the girl", "the boy's", "the girl's",
       "a boy and a girl", "a girl", "a boy", "a girl"},
      {"a girl", "a boy", "the girl", "the boy", "the girl", "the boy", "the girl's", "the boy's",
       "a girl and a boy", "a boy", "a girl", "a boy"},
      {"one stranger", "another stranger", "the first stranger", "the other stranger", "the first stranger",
       "the other stranger", "the first stranger's", "the other stranger's", "two strangers", "one stranger",
       "another stranger", "another stranger"},
      {"a gentleman", "a lady", "the gentleman", "the lady", "the gentleman", "the lady", "the gentleman's",
       "the lady's", "a gentleman and a lady", "a lady", "a gentleman", "a lady"},
      {"one partner", "the other partner", "the first partner", "the other partner", "the first partner",
       "the other partner", "the first partner's", "the other partner's", "two partners", "one partner",
       "the other partner", "the other partner"},
  };
  return casts;
}

struct Manners {
  std::vector<std::string> slow, quick, angry, happy, shy, once, twice, thrice, four, far, close;
};

const Manners& training_manners() {
  static const Manners m = {{"slowly", "very slowly", "at a slow pace"},
                            {"quickly", "fast", "in a hurry"},
                            {"angrily", "in anger"},
                            {"happily", "cheerfully", "joyfully"},
                            {"shyly", "timidly"},
                            {"", "once"},
                            {"twice"},
                            {"three times"},
                            {"four times"},
                            {"from far away", "from a distance"},
                            {"from close by", "from a step away"}};
  return m;
}

const Manners& heldout_manners() {
  static const Manners m = {{"unhurriedly", "sluggishly"},
                            {"rapidly", "swiftly", "hastily"},
                            {"irately", "crossly"},
                            {"gleefully", "merrily"},
                            {"bashfully", "sheepishly"},
                            {"", "a single time"},
                            {"two times", "a couple of times"},
                            {"thrice", "three separate times"},
                            {"four separate times"},
                            {"from afar", "from across the room"},
                            {"at close range", "nearby"}};
  return m;
}

std::string side(int s) { return s == kLeft ? "left" : "right"; }

std::string with_space(const std::string& word) { return word.empty() ? word : " " + word; }

std::string pick_from(Rng& rng, const std::vector<std::string>& options) {
  return options.empty() ? std::string() : options[rng() % options.size()];
}

// The manner slot: the emotion, else the speed, else the amplitude, in this phrasing's words.
std::string manner(const ClipFacts& f, const CaptionSet& set, const Manners& m, bool heldout, Rng& rng) {
  if (f.emotion == kAngry) return pick_from(rng, m.angry);
  if (f.emotion == kHappy) return pick_from(rng, m.happy);
  if (f.emotion == kShy) return pick_from(rng, m.shy);
  if (f.speed < 0) return pick_from(rng, m.slow);
  if (f.speed > 0) return pick_from(rng, m.quick);
  if (f.amplitude > 0) return pick_from(rng, heldout ? set.big_heldout : set.big);
  if (f.amplitude < 0) return pick_from(rng, heldout ? set.small_heldout : set.small);
  return "";
}

std::string times(const ClipFacts& f, const Manners& m, Rng& rng) {
  switch (f.repeats) {
    case 1: return pick_from(rng, m.once);
    case 2: return pick_from(rng, m.twice);
    case 3: return pick_from(rng, m.thrice);
    case 4: return pick_from(rng, m.four);
    default: return "";
  }
}

// Chooses one alternative of every [a|b|c].
std::string expand_choices(const std::string& t, Rng& rng) {
  std::string out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '[') {
      out += t[i];
      continue;
    }
    const size_t close = t.find(']', i);
    std::vector<std::string> options(1);
    for (size_t j = i + 1; j < close; ++j) {
      if (t[j] == '|') options.emplace_back();
      else options.back() += t[j];
    }
    out += options[rng() % options.size()];
    i = close;
  }
  return out;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

std::string render(const std::string& tmpl, const ClipFacts& f, const CaptionSet& set, bool heldout, Rng& rng) {
  const Cast& c = pick(rng, heldout ? heldout_casts() : training_casts());
  const Manners& m = heldout ? heldout_manners() : training_manners();
  std::string s = expand_choices(tmpl, rng);
  const std::pair<const char*, std::string> slots[] = {
      {"{AB}", c.AB}, {"{Bs}", c.Bs}, {"{A2}", c.A2}, {"{B2}", c.B2}, {"{Ao}", c.Ao}, {"{Bo}", c.Bo}, {"{Ap}", c.Ap},
      {"{Bp}", c.Bp}, {"{PB}", c.PB}, {"{PA}", c.PA}, {"{A}", c.A},   {"{B}", c.B},
      {"{hand}", f.hand >= 0 ? side(f.hand) : "right"}, {"{ohand}", f.other_hand >= 0 ? side(f.other_hand) : "right"},
      {"{leg}", f.leg >= 0 ? side(f.leg) : "right"}, {"{dir}", f.turn > 0 ? "counterclockwise" : "clockwise"},
      {"{pdir}", f.turn > 0 ? "left" : "right"}, {"{how}", with_space(manner(f, set, m, heldout, rng))},
      {"{times}", with_space(times(f, m, rng))},
      {"{dist}", with_space(f.distance > 0 ? pick_from(rng, m.far) : f.distance < 0 ? pick_from(rng, m.close) : "")},
  };
  for (const auto& [slot, text] : slots) replace_all(s, slot, text);
  replace_all(s, "  ", " ");
  replace_all(s, " ,", ",");
  replace_all(s, " .", ".");
  replace_all(s, " ;", ";");
  replace_all(s, " :", ":");
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

CaptionSet caption_set(const ClipFacts& f) {
  CaptionSet set;
  if (greeting_captions(f, set) || rough_captions(f, set) || social_captions(f, set) || together_captions(f, set)) {
    return set;
  }
  return set;
}

// Three distinct captions from the templates, those that can say the clip's modifiers first.
std::vector<std::string> three_captions(const ClipFacts& f, Rng& rng, bool heldout) {
  const CaptionSet set = caption_set(f);
  const std::vector<std::string>& pool = heldout ? set.heldout : set.train;
  std::vector<size_t> order(pool.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng() % (i + 1)]);
  const bool has_manner = f.emotion != kCalm || f.speed != 0 || f.amplitude != 0;
  auto says = [&](size_t i) {
    const std::string& t = pool[i];
    return (has_manner && t.find("{how}") != std::string::npos) + (f.repeats > 1 && t.find("{times}") != std::string::npos) +
           (f.distance != 0 && t.find("{dist}") != std::string::npos);
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return says(x) > says(y); });
  std::vector<std::string> out;
  for (int round = 0; round < 4 && out.size() < 3; ++round) {
    for (size_t i = 0; i < order.size() && out.size() < 3; ++i) {
      std::string c = render(pool[order[i]], f, set, heldout, rng);
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::string side_word(const ClipFacts& f) {
  if (f.kind == "kick") return side(f.leg);
  if (f.kind == "push") return f.variant == 1 ? side(f.hand) : "";
  if (f.kind == "handshake" || f.kind == "salute") return "";
  return f.hand >= 0 ? side(f.hand) : "";
}

std::vector<std::string> make_captions(const ClipFacts& facts, Rng& rng) { return three_captions(facts, rng, false); }

std::vector<std::string> make_heldout_captions(const ClipFacts& facts, Rng& rng) {
  return three_captions(facts, rng, true);
}

namespace {

bool says_any(const std::string& text, const std::vector<std::string>& phrases) {
  for (const auto& p : phrases) {
    if (p.empty()) continue;
    for (size_t at = text.find(p); at != std::string::npos; at = text.find(p, at + 1)) {
      const bool start = at == 0 || !std::isalpha(static_cast<unsigned char>(text[at - 1]));
      const size_t e = at + p.size();
      const bool end = e >= text.size() || !std::isalpha(static_cast<unsigned char>(text[e]));
      if (start && end) return true;
    }
  }
  return false;
}

std::vector<std::string> both(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

}  // namespace

MannerSaid manner_said(const std::string& kind, const std::string& caption) {
  std::string text;
  for (char c : caption) text += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const Manners& t = training_manners();
  const Manners& h = heldout_manners();
  ClipFacts f;
  f.kind = kind;
  const CaptionSet set = caption_set(f);
  MannerSaid m;
  if (says_any(text, both(t.slow, h.slow))) m.speed = -1;
  if (says_any(text, both(t.quick, h.quick))) m.speed = 1;
  if (says_any(text, both(set.big, set.big_heldout))) m.amplitude = 1;
  if (says_any(text, both(set.small, set.small_heldout))) m.amplitude = -1;
  if (says_any(text, both(t.angry, h.angry))) m.emotion = kAngry;
  if (says_any(text, both(t.happy, h.happy))) m.emotion = kHappy;
  if (says_any(text, both(t.shy, h.shy))) m.emotion = kShy;
  if (says_any(text, both(t.once, h.once))) m.repeats = 1;
  if (says_any(text, both(t.twice, h.twice))) m.repeats = 2;
  if (says_any(text, both(t.thrice, h.thrice))) m.repeats = 3;
  if (says_any(text, both(t.four, h.four))) m.repeats = 4;
  if (says_any(text, both(t.far, h.far))) m.distance = 1;
  if (says_any(text, both(t.close, h.close))) m.distance = -1;
  return m;
}

const std::vector<std::string>& heldout_phrases() {
  static const std::vector<std::string> phrases = {
      // subjects
      "boy", "girl", "stranger", "strangers", "gentleman", "lady", "partner", "partners",
      // manners, repetitions, distances
      "unhurriedly", "sluggishly", "rapidly", "swiftly", "hastily", "irately", "crossly", "gleefully", "merrily",
      "bashfully", "sheepishly", "a single time", "two times", "a couple of times", "thrice", "separate times",
      "from afar", "from across the room", "at close range", "nearby", "vigorously", "limply", "large", "tiny",
      "profoundly", "barely", "forcefully", "softly", "powerfully", "weakly", "broad", "subtle", "heavily",
      // verbs and nouns
      "clasp", "clasped", "grips", "gripping", "embrace", "embraces", "embraced", "squeezes", "flaps", "signals",
      "hello", "smack", "smacks", "knock", "knocks", "knocked", "knuckles", "waist", "incline", "inclines",
      "unison", "simultaneously", "military", "leap", "leaping", "hops", "rejoice", "shove", "shoves", "shoved",
      "totters", "reels", "jabs", "jabbed", "strikes", "striking", "evades", "lashes", "lash", "withdraws",
      "brawl", "retaliates", "parries", "scuffle", "bicker", "squabbles", "gesticulating", "furiously", "dispute",
      "heated", "tugs", "tugged", "hauls", "yanks", "balks", "crash", "pursues", "pursuit", "bolts", "sprint",
      "dashes", "scampers", "stride", "advances", "advance", "halt", "presents", "presented", "delivers",
      "parcel", "gift", "revolve", "whirl", "strokes", "stroked", "indicates", "glances", "glance over",
      "discuss", "converses", "converse", "soothes", "soothed", "reassures", "assists", "hoists", "hoisted",
      "patty-cake", "rhythmically", "stroll", "strolls", "interlocked", "interlocks", "alongside", "escorts",
      "escorted", "ushers", "glide", "glides", "gliding", "pirouette", "cross paths", "crosses paths",
  };
  return phrases;
}

}  // namespace hitmm::synth
