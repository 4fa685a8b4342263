// Caption templates of the greetings: handshake, hug, wave, high-five, fist bump, bows, salute,
// the jump-and-hug celebration.
#include "synth_caption_tables.h"

namespace hitmm::synth {

bool greeting_captions(const ClipFacts& f, CaptionSet& c) {
  const std::string& k = f.kind;
  if (k == "handshake") {
    c.train = {
        "{A} [walks up to {B}{dist} and |]shakes {Bp} hand{how}.",
        "{A} [extends|holds out|offers] the right hand{how}, and {B2} [shakes it|takes it and shakes it].",
        "{AB} [shake hands|greet each other with a handshake|exchange a handshake]{how}.",
        "{AB} shake right hands{how}[ and let go|].",
        "{PB} is offered a handshake{how} by {PA} and accepts it.",
        "[Standing face to face|Facing each other], {AB} shake hands{how}.",
        "{A} greets {B} with a handshake{how}[, and {B2} shakes back|].",
        "A handshake{how}: {A} reaches out and {Bs} takes the hand.",
    };
    c.heldout = {
        "{AB} clasp right hands{how}[ in greeting|].",
        "{A} grips {Bp} palm{how} and the two clasp hands.",
        "{PB} has a hand clasped{how} by {PA}.",
    };
    c.big = {"firmly", "energetically"};
    c.small = {"lightly", "briefly"};
    c.big_heldout = {"vigorously"};
    c.small_heldout = {"limply"};
    return true;
  }
  if (k == "hug") {
    c.train = {
        "{AB} [hug each other|give each other a hug|hug]{how}.",
        "{A} opens both arms{how} and {B2} [joins the hug|hugs back|returns the hug].",
        "{A} [wraps both arms around|hugs] {B}{how}, who hugs back.",
        "{A} walks up to {B}{dist} and they hug{how}.",
        "{PB} is hugged{how} by {PA}[ and hugs back|].",
        "{AB} [share a warm hug|hug warmly|hug tightly]{how}.",
        "[Two friends standing close|Two people] hug{how} for a while.",
    };
    c.heldout = {
        "{AB} embrace{how}[ warmly|].",
        "{A} squeezes {B} in a big embrace{how}.",
        "{PB} is embraced{how} by {PA}.",
    };
    return true;
  }
  if (k == "wave") {
    c.train = {
        "{A} waves{how} with the {hand} hand, and {B2} [waves back|waves in return].",
        "{A} [raises the {hand} hand and waves|waves the {hand} hand]{how}, and {B2} waves back with the {ohand} hand.",
        "{AB} wave at each other{how}; the first [uses|waves with] the {hand} hand.",
        "{A} greets {B}{dist} by waving the {hand} hand{how}[, and {B2} waves back|].",
        "{A} waves the {hand} hand at {B}{how}.",
        "{PB} is waved at{how} by {PA} with the {hand} hand[ and waves back|].",
        "With the {hand} hand, {A} waves{how}{dist}[ and {B2} answers with a wave|].",
    };
    c.heldout = {
        "{A} flaps the {hand} hand{how} toward {B}{dist} in greeting.",
        "{A} signals hello{how} with the {hand} hand, and {B2} signals back.",
        "{PB} gets a hello{how} from {PA}, whose {hand} hand flaps in the air.",
    };
    c.big = {"with a big wave", "widely"};
    c.small = {"with a small wave", "a little"};
    c.big_heldout = {"with a large wave"};
    c.small_heldout = {"with a tiny wave"};
    return true;
  }
  if (k == "high_five") {
    const std::string both = f.hand == f.other_hand ? "their {hand} hands" : "the {hand} and the {ohand} hand";
    c.train = {
        "{A} raises the {hand} hand{how} and {B2} [gives a high five|high-fives it|slaps it].",
        "{AB} give each other a high five{how} with " + both + ".",
        "{A} holds up the {hand} hand{how}, and {Bs} [slaps it|high-fives it].",
        "{AB} high-five{how}, the first with the {hand} hand.",
        "{A} [walks up{dist} and |]lifts the {hand} palm{how}, and {Bs} high-fives it.",
        "{PB} is given a high five{how} by {PA} with the {hand} hand.",
    };
    c.heldout = {
        "{AB} smack palms{how}, the first with the {hand} hand.",
        "{A} smacks the {hand} palm against {Bp}{how}.",
        "{PB} gets a {hand}-handed smack of palms{how} from {PA}.",
    };
    return true;
  }
  if (k == "fist_bump") {
    c.train = {
        "{A} holds out the {hand} fist{how} and {B2} [bumps it|bumps it with a fist].",
        "{AB} bump fists{how}[; the first uses the {hand} hand|, the first with the {hand} hand].",
        "{A} extends the {hand} fist{how}, and {Bs} bumps it with the {ohand} fist.",
        "{AB} greet each other with a fist bump{how}, the first [using|with] the {hand} hand.",
        "{A} [walks up{dist} and |]offers a fist bump with the {hand} hand{how}, and {B2} [returns it|answers it].",
        "{PB} is offered a {hand} fist{how} by {PA} and bumps it.",
    };
    c.heldout = {
        "{AB} knock knuckles{how}, the first with the {hand} hand.",
        "{A} knocks the {hand} knuckles against {Bp}{how}.",
        "{PB} gets a knock of the knuckles{how} from the {hand} hand of {PA}.",
    };
    return true;
  }
  if (k == "bow") {
    const std::string hands = f.variant == 1 ? "[ with hands together in front|]" : "";
    c.train = {
        "{AB} bow to each other{how}[ politely| respectfully|].",
        "{A} bows{how}, and {B2} [bows back|returns the bow].",
        "{A} bows{how} to {B}, and {B2} returns the bow" + hands + ".",
        "[Standing face to face|Facing each other], {AB} bow{how}" + hands + ".",
        "{A} bends forward in a bow{how}, and {B2} [answers with a bow|bows as well].",
        "{PB} is greeted with a bow{how} by {PA} and bows back.",
    };
    c.heldout = {
        "{A} bends at the waist{how}, and {B2} inclines in return.",
        "{AB} incline toward each other{how} from the waist.",
        "{PB} is saluted with a bend of the waist{how} by {PA}.",
    };
    c.big = {"deeply", "low"};
    c.small = {"slightly", "briefly"};
    c.big_heldout = {"profoundly"};
    c.small_heldout = {"barely"};
    return true;
  }
  if (k == "bow_together") {
    c.train = {
        "{AB} bow to each other at the same time{how}{times}.",
        "{AB} bow together{how}{times}[ and straighten up|].",
        "At the same moment, {A} and {Bs} bow{how}{times}.",
        "{A} and {Bs} face each other and bow together{how}{times}.",
        "{AB} [exchange a bow|bow at the same moment]{how}{times}.",
    };
    c.heldout = {
        "{AB} incline from the waist in unison{how}{times}.",
        "{AB} simultaneously bend at the waist{how}{times}.",
        "In unison, {A} and {Bs} bow{how}{times}.",
    };
    c.big = {"deeply", "low"};
    c.small = {"slightly", "briefly"};
    c.big_heldout = {"profoundly"};
    c.small_heldout = {"barely"};
    return true;
  }
  if (k == "salute") {
    c.train = {
        "{A} salutes {B}{how}, and {B2} [salutes back|returns the salute].",
        "{A} raises the right hand to the forehead in a salute{how}, and {B2} [returns it|salutes too].",
        "{AB} salute each other{how}.",
        "{PB} is saluted{how} by {PA} and salutes back.",
        "[Standing at attention|Facing each other], {A} salutes{how} and {Bs} answers the salute.",
    };
    c.heldout = {
        "{A} gives {B} a military greeting{how}, and {B2} gives one back.",
        "{AB} exchange military greetings{how}, hands at the brow.",
        "{PB} receives a military greeting{how} from {PA} and returns it.",
    };
    return true;
  }
  if (k == "celebrate") {
    c.train = {
        "{A} jumps for joy{how}{times} and then runs over to hug {B}.",
        "{AB} jump{how}{times} to celebrate and then hug.",
        "{A} [celebrates|cheers] by jumping{how}{times}, {B2} jumps too, and they hug.",
        "{AB} celebrate{how}: they jump{times} and hug each other.",
        "After jumping{how}{times} with joy, {A} hugs {B}.",
        "{PB} is hugged by {PA} after they both jump{how}{times}.",
    };
    c.heldout = {
        "{AB} leap{how}{times} and rejoice with an embrace.",
        "{A} hops{how}{times} with delight and then embraces {B}.",
        "{AB} rejoice{how}, leaping{times} before they embrace.",
    };
    c.big = {"high", "up high"};
    c.small = {"a little", "lightly"};
    c.big_heldout = {"vigorously"};
    c.small_heldout = {"softly"};
    return true;
  }
  return false;
}

}  // namespace hitmm::synth
