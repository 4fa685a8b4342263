// Caption templates of kinds that move together: arm in arm, side by side, leading by the hand,
// the waltz, passing each other.
#include "synth_caption_tables.h"

namespace hitmm::synth {

bool together_captions(const ClipFacts& f, CaptionSet& c) {
  const std::string& k = f.kind;
  if (k == "arm_in_arm") {
    c.train = {
        "{AB} walk arm in arm{how}.",
        "{A} links arms with {B} and they walk forward together{how}.",
        "{A} hooks an arm through {Bp} arm, and they walk off arm in arm{how}.",
        "{AB} link arms and walk side by side{how}.",
        "{PB} is taken by the arm by {PA}, and they walk together{how}.",
        "Arm in arm, {AB} walk a few steps{how} and stop.",
    };
    c.heldout = {
        "{AB} stroll with elbows interlocked{how}.",
        "{A} interlocks elbows with {B} and they stroll{how}.",
        "Elbows interlocked, {A} and {Bs} stroll ahead{how}.",
    };
    return true;
  }
  if (k == "side_by_side") {
    c.train = {
        "{AB} walk side by side{how}.",
        "{A} and {Bs} walk forward next to each other{how}[ and glance at each other|].",
        "{A} starts walking{how} and {Bs} walks beside {Ao}.",
        "{AB} walk together{how}, side by side, and stop.",
        "{PB} walks beside {PA}{how}, side by side.",
        "Side by side, {AB} walk a few steps{how}.",
    };
    c.heldout = {
        "{AB} stroll alongside each other{how}.",
        "{A} strolls{how} with {B} alongside.",
        "{PB} strolls alongside {PA}{how}.",
    };
    return true;
  }
  if (k == "lead_by_hand") {
    c.train = {
        "{A} leads {B} by the hand{how}.",
        "{A} takes {Bp} hand and leads {Bo} forward{how}, and {B2} follows.",
        "{A} holds {Bp} hand and walks ahead{how}, leading {Bo}.",
        "{PB} is led by the hand{how} by {PA}.",
        "Holding hands, {A} walks a step ahead and leads {B}{how}.",
        "{A} guides {B} by the hand{how}, and {B2} follows behind.",
    };
    c.heldout = {
        "{A} escorts {B} by the hand{how}.",
        "{PB} is escorted{how} by {PA}, hand in hand.",
        "{A} ushers {B} along{how}, holding {Bp} hand.",
    };
    return true;
  }
  if (k == "waltz") {
    c.train = {
        "{AB} waltz {dir}{how} and the first twirls the second.",
        "{A} and {Bs} dance a waltz{how}, turning {dir}, and {B2} spins under {Ap} arm.",
        "{AB} do a ballroom dance{how}, turning {dir}, ending with a twirl.",
        "{A} waltzes with {B}{how} and then twirls {Bo}.",
        "{PB} is twirled by {PA} at the end of a waltz{how}.",
        "In a ballroom hold, {AB} turn {dir}{how} and finish with a spin.",
    };
    c.heldout = {
        "{AB} glide {dir} across the floor{how}, then one makes a pirouette.",
        "{A} glides {dir} with {B}{how}, and {B2} does a pirouette.",
        "{PB} does a pirouette after gliding {dir}{how} with {PA}.",
    };
    return true;
  }
  if (k == "pass_by") {
    const std::string nod = f.variant == 1 ? "[ and nod| and nod to each other]" : "";
    c.train = {
        "{AB} walk past each other{how}" + nod + ".",
        "{A} and {Bs} pass each other{how}" + nod + ", walking in opposite directions.",
        "{A} walks past {B}{how}, who walks the other way" + nod + ".",
        "{AB} pass by each other{how}" + nod + ".",
        "{PB} is passed{how} by {PA}, each walking the other way" + nod + ".",
        "Walking in opposite directions, {AB} pass{how}" + nod + ".",
    };
    c.heldout = {
        "{AB} cross paths{how}" + nod + ".",
        "{A} crosses paths with {B}{how}" + nod + ".",
        "Heading opposite ways, {A} and {Bs} cross paths{how}" + nod + ".",
    };
    return true;
  }
  return false;
}

}  // namespace hitmm::synth
