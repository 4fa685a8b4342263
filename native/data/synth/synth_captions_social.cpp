// Caption templates of social kinds: walking up to each other, handing over, dancing, patting,
// pointing, conversation, comforting, helping up, pat-a-cake.
#include "synth_caption_tables.h"

namespace hitmm::synth {

bool social_captions(const ClipFacts& f, CaptionSet& c) {
  const std::string& k = f.kind;
  if (k == "walk_toward") {
    const std::string nod = f.variant == 1 ? " and nod" : "";
    c.train = {
        "{AB} walk toward each other{how} and stop face to face" + nod + ".",
        "{A} walks toward {B}{how}, who also [approaches|walks closer], and they stop facing each other.",
        "{A} walks forward{how}, {B2} walks toward the first, and they meet face to face.",
        "{AB} approach each other{how} and stop [close together|in front of each other]" + nod + ".",
        "{AB} walk up to each other{how} and [come to a stop|stop].",
        "{PB} is approached{how} by {PA}, and they meet in the middle" + nod + ".",
    };
    c.heldout = {
        "{AB} stride toward one another{how} and halt" + nod + ".",
        "{A} advances{how} on {B}, who advances too, and they halt.",
        "{AB} advance{how} until they halt face to face.",
    };
    return true;
  }
  if (k == "give") {
    c.train = {
        "{A} hands [an object|something|an item] to {B}{how} with the {hand} hand.",
        "{A} holds out something in the {hand} hand{how}, and {B2} [takes it|receives it].",
        "{A} gives [an item|an object] to {B}{how} using the {hand} hand, and {B2} takes it with the {ohand} hand.",
        "{AB} exchange an object{how}: the first hands it over with the {hand} hand.",
        "{A} [walks up{dist} and |]passes something to {B}{how} with the {hand} hand.",
        "{PB} is handed something{how} by {PA}, who uses the {hand} hand.",
    };
    c.heldout = {
        "{A} presents a gift to {B}{how} with the {hand} hand.",
        "{A} delivers a parcel{how} into {Bp} hand, using the {hand} hand.",
        "{PB} is presented with a parcel{how} from the {hand} hand of {PA}.",
    };
    return true;
  }
  if (k == "dance") {
    c.train = {
        "{AB} hold hands and turn around together {dir}{how}.",
        "{A} takes both hands of {B} and they dance{how}, [turning|circling] {dir}.",
        "{A} and {Bs} hold both hands and spin {dir}{how} in a dance.",
        "{AB} dance holding hands{how}, [circling|going round] {dir}.",
        "Holding each other's hands, {AB} turn in a circle {dir}{how}.",
    };
    c.heldout = {
        "{AB} join hands and revolve {dir}{how}.",
        "{AB} whirl {dir}{how}, hands joined.",
        "Hands joined, {A} and {Bs} revolve {dir}{how}.",
    };
    return true;
  }
  if (k == "pat_shoulder") {
    c.train = {
        "{A} pats {B} on the shoulder{times} with the {hand} hand{how}[ to comfort them|].",
        "{A} puts the {hand} hand on {Bp} shoulder and pats it{times}{how}, and {B2} looks up.",
        "{A} comforts {B} by patting {Bp} shoulder{times} with the {hand} hand{how}.",
        "{AB} stand close; the first pats the other's shoulder{times}{how} with the {hand} hand.",
        "{PB} is patted on the shoulder{times}{how} by {PA} with the {hand} hand.",
        "{A} [walks up{dist} and |]pats {Bp} shoulder{times} with the {hand} hand{how}.",
    };
    c.heldout = {
        "{A} gives {Bp} shoulder a few strokes{times}{how} with the {hand} hand.",
        "{PB} gets {Bp} shoulder stroked{times}{how} by the {hand} hand of {PA}.",
        "{A} strokes {Bp} shoulder{times}{how}, using the {hand} hand.",
    };
    c.big = {"firmly"};
    c.small = {"gently", "lightly"};
    c.big_heldout = {"heavily"};
    c.small_heldout = {"softly"};
    return true;
  }
  if (k == "point") {
    c.train = {
        "{A} points to the {pdir} with the {hand} hand{how}, and {B2} [turns to look|looks there].",
        "{A} points [somewhere|into the distance]{how} with the {hand} hand, and {B2} looks in that direction.",
        "{A} raises the {hand} arm and points to the {pdir}{how}, and {B2} turns to see.",
        "{AB} stand facing each other; one points{how} with the {hand} hand and the other looks.",
        "{PB} is shown something to the {pdir}{how} by {PA}, who points with the {hand} hand.",
    };
    c.heldout = {
        "{A} indicates a spot to the {pdir}{how} with the {hand} hand, and {B2} glances over.",
        "{PB} glances where {PA} indicates{how} with the {hand} hand.",
        "Using the {hand} hand, {A} indicates something{how} and {B2} glances at it.",
    };
    return true;
  }
  if (k == "converse") {
    c.train = {
        "{AB} [talk|chat|have a conversation]{how}, gesturing with their hands.",
        "{A} talks to {B}{how} with hand gestures, and {B2} answers.",
        "{AB} have a [lively|friendly] conversation{how}, taking turns to speak.",
        "{A} explains something to {B}{how}, moving both hands, and {B2} replies.",
        "{PB} is talked to{how} by {PA} and [nods and answers|replies with gestures].",
        "[Standing face to face|Facing each other], {AB} chat{how} and gesture.",
    };
    c.heldout = {
        "{AB} discuss something{how}, gesticulating.",
        "{A} converses with {B}{how}, gesticulating as {A2} speaks.",
        "{AB} converse{how}, hands in motion.",
    };
    c.big = {"with big gestures"};
    c.small = {"with small gestures"};
    c.big_heldout = {"with broad gestures"};
    c.small_heldout = {"with subtle gestures"};
    return true;
  }
  if (k == "comfort") {
    const std::string hands = f.variant == 1 ? "both hands" : "the {hand} hand";
    const std::string on = f.variant == 1 ? "on {Bp} shoulders" : "on {Bp} shoulder";
    c.train = {
        "{A} [comforts|consoles] {B}{how}, resting " + hands + " " + on + ".",
        "{A} puts " + hands + " " + on + "{how} to comfort {Bo}.",
        "{A} [walks up{dist} and |]places " + hands + " " + on + "{how}, and {B2} looks up.",
        "{PB} is comforted{how} by {PA}, who puts " + hands + " " + on + ".",
        "{A} consoles {B}{how} with " + hands + " " + on + ".",
        "With " + hands + " " + on + ", {A} comforts {Bo}{how}.",
    };
    c.heldout = {
        "{A} soothes {B}{how}, " + hands + " laid " + on + ".",
        "{A} reassures {B}{how} by laying " + hands + " " + on + ".",
        "{PB} is soothed{how} by {PA} with " + hands + " " + on + ".",
    };
    return true;
  }
  if (k == "help_up") {
    c.train = {
        "{A} helps {B} up from kneeling{how}, pulling with the {hand} hand.",
        "{A} offers the {hand} hand to {B}, who is kneeling, and pulls {Bo} to [the|{Bp}] feet{how}.",
        "{PB} kneels on the ground and is helped up{how} by {PA}, who pulls with the {hand} hand.",
        "{PB} is helped up{how} by {PA}, who holds out the {hand} hand.",
        "{A} [walks up{dist} and |]pulls {B} up from a kneel{how} with the {hand} hand.",
        "Holding {Bp} hand in the {hand} hand, {A} helps {Bo} stand up from kneeling{how}.",
    };
    c.heldout = {
        "{A} assists {B} in rising{how}, hoisting with the {hand} hand.",
        "{A} hoists {B} off one knee{how} with the {hand} hand.",
        "{PB} is hoisted upright{how} by the {hand} hand of {PA}.",
    };
    return true;
  }
  if (k == "pat_a_cake") {
    c.train = {
        "{AB} play pat-a-cake{how}, clapping their hands together{times}.",
        "{A} and {Bs} clap each other's hands{times}{how}.",
        "{AB} clap their hands together{times}{how} in a clapping game.",
        "{A} claps and meets {Bp} palms{times}{how} in a clapping game.",
        "Facing each other, {AB} clap hands together{times}{how}.",
    };
    c.heldout = {
        "{AB} play patty-cake{how}, palms meeting{times}.",
        "{A} slaps palms with {B} rhythmically{times}{how}.",
        "{AB} rhythmically smack palms{times}{how}.",
    };
    return true;
  }
  return false;
}

}  // namespace hitmm::synth
