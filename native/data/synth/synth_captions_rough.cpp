// Caption templates of rough kinds: push, punch, kick, the fight exchange, quarrel, pulls,
// bumping into each other, chase, tag.
#include "synth_caption_tables.h"

namespace hitmm::synth {

bool rough_captions(const ClipFacts& f, CaptionSet& c) {
  const std::string& k = f.kind;
  if (k == "push") {
    const std::string how = f.variant == 1 ? " with the {hand} hand" : "[ with both hands|]";
    c.train = {
        "{A} pushes {B}{how}" + how + ", and {B2} [staggers backward|stumbles back].",
        "{A} [walks up{dist} and |]pushes {B} in the chest{how}" + how + ".",
        "{A} pushes {B} away{how}" + how + "[, making them stagger back|].",
        "{PB} is pushed{how} by {PA}" + how + "[ and stumbles back|].",
        "{AB} face each other; the first pushes the second{how}" + how + ".",
        "With a push{how}" + how + ", {A} sends {B} stumbling back.",
    };
    c.heldout = {
        "{A} shoves {B}{how}" + how + " and {B2} totters backward.",
        "{A} gives {B} a shove{how}" + how + ".",
        "{PB} is shoved{how} by {PA}" + how + " and reels back.",
    };
    c.big = {"hard", "with force"};
    c.small = {"gently", "lightly"};
    c.big_heldout = {"forcefully"};
    c.small_heldout = {"softly"};
    return true;
  }
  if (k == "punch") {
    static const char* const react[] = {"blocks it with a raised arm", "leans back to avoid it", "leans aside to avoid it",
                                        "ducks under it"};
    const std::string how = react[f.variant];
    const std::string short_how = f.variant == 0 ? "blocks" : "dodges";
    c.train = {
        "{A} [throws a punch|punches]{how}{times} with the {hand} hand, and {B2} " + short_how + " it.",
        "{A} punches at {B}{how}{times} with the {hand} fist, and {B2} " + how + ".",
        "{A} swings a {hand} punch at {B}{how}{times}, who " + short_how + " it.",
        "{AB} [spar|fight]: the first punches{how}{times} with the {hand} hand and the second " + short_how + ".",
        "{A} attacks{how} with a {hand} punch{times}, and {B2} " + how + ".",
        "{PB} is punched at{how}{times} by {PA} with the {hand} hand and " + short_how + " it.",
        "{A} punches{how}{times} with the {hand} hand.",
    };
    c.heldout = {
        "{A} jabs{how}{times} at {B} with the {hand} fist.",
        "{A} strikes{how}{times} with the {hand} fist, and {B2} evades.",
        "{PB} is jabbed at{how}{times} with the {hand} fist of {PA}.",
    };
    c.big = {"hard", "with force"};
    c.small = {"lightly"};
    c.big_heldout = {"powerfully"};
    c.small_heldout = {"weakly"};
    return true;
  }
  if (k == "kick") {
    c.train = {
        "{A} kicks{how} with the {leg} leg, and {B2} [steps back|backs away].",
        "{A} kicks at {B}{how} with the {leg} foot, and {B2} [backs away|retreats].",
        "{A} throws a {leg} kick{how} at {B}, who retreats to avoid it.",
        "{AB} face each other; one kicks{how} with the {leg} leg and the other moves back.",
        "{A} lifts the {leg} leg and kicks forward{how}, and {B2} steps backward.",
        "{PB} is kicked at{how} by {PA} with the {leg} leg and steps back.",
    };
    c.heldout = {
        "{A} lashes out{how} with the {leg} foot, and {B2} withdraws.",
        "{A} aims the {leg} foot at {B}{how}; {B2} withdraws.",
        "{PB} withdraws from a {leg}-footed lash{how} by {PA}.",
    };
    c.big = {"high"};
    c.small = {"low"};
    c.big_heldout = {"forcefully"};
    c.small_heldout = {"softly"};
    return true;
  }
  if (k == "fight") {
    const std::string answer = f.variant == 0 ? "blocks" : "leans back from";
    c.train = {
        "{A} punches{how} with the {hand} hand, {B2} blocks and punches back.",
        "{AB} fight{how}: the first punches with the {hand} hand, the second blocks and counters.",
        "{A} throws a {hand} punch{how}, {Bs} blocks it and counters, and the first " + answer + " the counter.",
        "{AB} [spar|exchange punches]{how}; the first leads with the {hand} hand.",
        "{PB} blocks a {hand} punch{how} from {PA} and hits back.",
        "A fight{how}: {A} attacks with the {hand} fist and {Bs} blocks and counterattacks.",
    };
    c.heldout = {
        "{AB} brawl{how}; the first jabs with the {hand} fist and the second retaliates.",
        "{A} jabs with the {hand} fist{how} and {B2} parries and retaliates.",
        "{AB} scuffle{how}, the first striking with the {hand} fist.",
    };
    return true;
  }
  if (k == "quarrel") {
    c.train = {
        "{AB} [argue|quarrel|have an argument]{how}, waving their arms angrily.",
        "{A} shouts at {B}{how} with angry gestures, and {B2} [argues back|yells back].",
        "{A} angrily [argues with|yells at] {B}{how}, and {B2} answers just as angrily.",
        "{AB} have an angry argument{how}, gesturing with their hands.",
        "{PB} is yelled at{how} by {PA} and argues back angrily.",
        "In an angry quarrel{how}, {A} gestures at {B} and {B2} gestures back.",
    };
    c.heldout = {
        "{AB} bicker{how}, gesticulating furiously.",
        "{A} squabbles with {B}{how}, both gesticulating.",
        "{AB} have a heated dispute{how}.",
    };
    c.big = {"with big gestures"};
    c.small = {"with small gestures"};
    c.big_heldout = {"with broad gestures"};
    c.small_heldout = {"with subtle gestures"};
    return true;
  }
  if (k == "pull") {
    c.train = {
        "{A} takes {Bp} hand with the {hand} hand and [pulls them along|pulls them forward]{how}.",
        "{A} grabs {B} by the hand with the {hand} hand and pulls{how}, and {B2} [follows|is dragged along].",
        "{A} holds {Bp} hand in the {hand} hand and drags them forward{how} while walking backward.",
        "{AB} hold hands; the first pulls the second{how} with the {hand} hand.",
        "{PB} is pulled by the hand{how} by {PA}, who uses the {hand} hand.",
        "{A} pulls {B} by the hand{how} using the {hand} hand, and {B2} [reluctantly follows|follows].",
    };
    c.heldout = {
        "{A} tugs {B} along by the hand{how}, gripping with the {hand} hand.",
        "{PB} is tugged forward{how} by the {hand} hand of {PA}.",
        "{A} hauls {B} forward{how}, holding on with the {hand} hand.",
    };
    return true;
  }
  if (k == "pull_elbow") {
    c.train = {
        "{A} grabs {B} by the elbow with the {hand} hand and pulls{how}, but {B2} resists.",
        "{A} pulls {B} by the arm{how} with the {hand} hand while {B2} leans back and resists.",
        "{A} takes {Bp} elbow in the {hand} hand and pulls{how}; {B2} resists, then gives in.",
        "{PB} is pulled by the elbow{how} by {PA}, who uses the {hand} hand, and [resists|leans back] before following.",
        "{A} [walks up{dist} and |]pulls {B} away by the elbow{how} with the {hand} hand.",
        "Holding {Bp} elbow with the {hand} hand, {A} pulls{how} and {B2} reluctantly follows.",
    };
    c.heldout = {
        "{A} yanks {B} by the elbow{how} with the {hand} hand, and {B2} balks.",
        "{PB} balks as {PA} tugs at the elbow{how} with the {hand} hand.",
        "{A} hauls {B} by the arm{how}, gripping with the {hand} hand, against {Bp} will.",
    };
    return true;
  }
  if (k == "bump") {
    c.train = {
        "{AB} walk without looking and bump into each other{how}.",
        "{A} [walks into|bumps into] {B}{how}, and they both step back.",
        "{AB} collide{how} shoulder to shoulder while walking.",
        "Not looking where they go, {A} and {Bs} bump into each other{how}.",
        "{PB} is bumped into{how} by {PA}, and both stagger.",
        "{A} bumps shoulders with {B}{how} and they look at each other.",
    };
    c.heldout = {
        "{AB} crash into each other{how} while walking.",
        "{A} knocks into {B}{how} shoulder first.",
        "{PB} gets knocked into{how} by {PA}.",
    };
    return true;
  }
  if (k == "chase") {
    const std::string turn = f.variant == 1 ? "turns and " : "";
    c.train = {
        "{A} [runs after|chases] {B}.",
        "{A} chases {B}, who [runs away|flees].",
        "{A} chases {B}, who " + turn + "runs off.",
        "{AB} run: one chases and the other runs away.",
        "{PB} is chased by {PA} and " + turn + "runs away.",
        "{A} runs toward {B}, who " + turn + "[runs off to escape|flees].",
    };
    c.heldout = {
        "{A} pursues {B}, who " + turn + "bolts.",
        "{PB} bolts as {PA} pursues.",
        "{AB} sprint, one in pursuit of the other.",
    };
    return true;
  }
  if (k == "tag") {
    c.train = {
        "{A} runs up to {B}, taps [the|{Bp}] {hand} shoulder{how} and runs away.",
        "{A} tags {B} on the {hand} shoulder{how} and runs off, and {B2} [turns to chase|gives chase].",
        "{AB} play tag: the first touches the second on the {hand} shoulder{how} and runs away.",
        "{PB} is tagged on the {hand} shoulder{how} by {PA}, who runs away.",
        "{A} sneaks up behind {B}, touches the {hand} shoulder{how} and runs.",
        "After tapping {Bp} {hand} shoulder{how}, {A} runs away and {B2} chases.",
    };
    c.heldout = {
        "{A} dashes up, touches {Bp} {hand} shoulder{how} and scampers off.",
        "{PB} gets touched on the {hand} shoulder{how} by {PA}, who dashes off.",
        "{A} scampers away{how} after touching {Bp} {hand} shoulder.",
    };
    return true;
  }
  return false;
}

}  // namespace hitmm::synth
