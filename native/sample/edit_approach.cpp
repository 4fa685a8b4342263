#include "edit_approach.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/sample/approach.h"
#include "hitmm/sample/contact_refinement.h"
#include "stance.h"
#include "warning_list.h"

namespace hitmm {

namespace {

constexpr int64_t lead_in_kept_tokens = 4;  // of the generation's lead-in before its closest moment, kept after a walk
constexpr double intended_root_shift_m = 0.3;  // how far the refinement may move the active person to its contacts

// progress's share [lo, hi) of a call; an inner "done" reads as the stage `done_as`.
ProgressCallback share(const ProgressCallback& progress, double lo, double hi, const char* done_as) {
  if (!progress) return {};
  return [progress, lo, hi, done_as](double f, const std::string& stage) {
    return progress(lo + (hi - lo) * f, stage == "done" ? done_as : stage);
  };
}

std::string metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f m", m);
  return text;
}

// person p's frames [first, first + n) of `to` taken from `from`'s frames [0, n).
void put(Interaction& to, const Interaction& from, int p, int64_t first, int64_t n, int64_t from_first = 0) {
  to.joints[p].slice(0, first, first + n).copy_(from.joints[p].slice(0, from_first, from_first + n));
  to.rotations[p].slice(0, first, first + n).copy_(from.rotations[p].slice(0, from_first, from_first + n));
  to.contacts[p].slice(0, first, first + n).copy_(from.contacts[p].slice(0, from_first, from_first + n));
}

// person p's frames [first, first + n) of x all set to its frame `frame` of `from`.
void hold(Interaction& x, const Interaction& from, int p, int64_t first, int64_t n, int64_t frame) {
  for (int64_t t = first; t < first + n; ++t) put(x, from, p, t, 1, frame);
}

// What the text's own generation asks of the region: where its motion goes (placed), how many
// frames of walking come first (walk), how many of the generation's first frames the walk replaces
// (overlap), or why the edit is made where the persons stand (note; empty with placed unset when
// nothing needs to change).
struct Placement {
  std::optional<Interaction> placed;
  int64_t walk = 0, overlap = 0;
  std::string note;
};

Placement place_text(const Pipeline& pipeline, const Interaction& source, const EditOptions& o, bool active_alone,
                     GenerateOptions go, const Interaction& alone, const ProgressCallback& progress) {
  Placement out;
  const int64_t T = source.n_frames(), len = o.end - o.start, ds = pipeline.frames_per_token();
  const int64_t lead_in_kept = lead_in_kept_tokens * ds;
  const Stance now = stance_at(source.joints, o.start);
  // Both persons' generation goes with its midpoint where theirs is; the active person's beside the
  // kept person at the generation's closest frame.
  auto place = [&](const Interaction& x) {
    if (!active_alone) return placed_at(x, now);
    const int64_t anchor = closest_frame(x);
    const int64_t at = std::clamp(o.start + out.walk - out.overlap + anchor, int64_t{0}, T - 1);
    return placed_beside(x, stance_at(source.joints, at), 1, anchor);
  };
  const Interaction first_try = place(alone);
  const Stance own = stance_at(first_try.joints, 0);
  double gap = now.distance - own.distance, turn = facing_change(own, now);
  if (active_alone) {
    gap = (own.pelvises[0] - now.pelvises[0]).norm().item<double>();
    turn = wrapped(heading(own, 0) - heading(now, 0));
  }
  if (gap <= approach_margin_m && std::abs(turn) <= approach_turn_rad) return out;  // they stand where it needs
  // A region from frame 0 to the end is the generation, placed; one from a later frame begins with
  // the walk. Kept frames after the region would need a walk back, which the model does not make (a
  // placed generation joined to kept frames by a few regenerated frames turns and steps in them).
  const int64_t walk = o.start > 0 ? approach_frames(pipeline, gap, turn, int64_t{1} << 40, !active_alone) : 0;
  const std::string why = "the persons stand " + metres(now.distance) + " apart at frame " + std::to_string(o.start) +
                          " and \"" + o.text + "\" stands them " + metres(own.distance) + " apart";
  if (o.end < T) {
    if (o.start > 0) {
      out.note = why + ": walking up is made only for a region that runs to the end (frame " + std::to_string(T) +
                 "), so the region is edited where they stand";
    }
    return out;
  }
  if (walk > len / 2 / ds * ds || len - walk < pipeline.min_frames()) {
    const int64_t by = T - std::max(2 * walk, walk + pipeline.min_frames());
    out.note = why + ": walking up takes about " + std::to_string(walk) + " of the region's " + std::to_string(len) +
               " frames, more than it can spare, so the region is edited where they stand (" +
               (by > 0 ? "start it by frame " + std::to_string(by) : std::string("edit from frame 0")) + ")";
    return out;
  }
  if (walk == 0) {
    out.placed = first_try;
    return out;
  }
  out.walk = walk;
  out.overlap = std::min(walk, std::max<int64_t>(0, closest_frame(alone) - lead_in_kept)) / ds * ds;
  go.frames = len - walk + out.overlap;
  const Interaction made = pipeline.generate(go, progress).interactions.front();
  // This generation's own closest moment may come earlier than the first one's: keep it.
  out.overlap = std::min(out.overlap, std::max<int64_t>(0, closest_frame(made) - lead_in_kept) / ds * ds);
  out.placed = place(made);
  return out;
}

}  // namespace

ApproachedEdit approached_edit(const Pipeline& pipeline, const Interaction& source, const EditOptions& o,
                               const ProgressCallback& progress) {
  ApproachedEdit out;
  out.rest = progress;
  const int64_t len = o.end - o.start;
  // Person 1 is the active one (Pipeline::edit trades the persons when the text makes person 2 act):
  // edited alone, it acts on its own, beside a kept person standing where it stands.
  const bool active_alone = o.persons == EditPersons::first;
  if (!o.approach || o.persons == EditPersons::second || len < pipeline.min_frames()) return out;
  if (active_alone) {
    const auto kept = source.joints[1].select(1, pelvis).slice(0, o.start, o.end);  // [len, 3]
    auto spread = [&](int axis) { return (kept.select(1, axis).max() - kept.select(1, axis).min()).item<double>(); };
    if (std::max(spread(0), spread(2)) > approach_margin_m) {
      return out;  // a kept person on the move: the motion is regenerated against its motion
    }
  }

  // The text's own generation for the region says how far apart, and facing how, it stands them.
  GenerateOptions go;
  go.text = o.text;
  go.frames = len;
  go.seed = o.seed;
  go.wordnet = o.wordnet;
  go.sampling = o.sampling;
  go.refine = o.refine;
  GenerateResult alone = pipeline.generate(go, share(progress, 0.0, 0.25, "text"));
  out.rest = share(progress, 0.25, 1.0, "done");
  const Placement plan = place_text(pipeline, source, o, active_alone, go, alone.interactions.front(),
                                    share(progress, 0.25, 0.5, "text"));
  out.note = plan.note;
  if (!plan.placed) return out;
  const Interaction& placed = *plan.placed;
  const int64_t walk = plan.walk;

  Interaction work = source;
  work.joints = source.joints.clone();
  work.rotations = source.rotations.clone();
  work.contacts = source.contacts.clone();
  for (int p = 0; p < 2; ++p) {
    if (active_alone && p != 0) continue;
    put(work, placed, p, o.start + walk, len - walk, plan.overlap);
    if (walk == 0) continue;
    hold(work, source, p, o.start, walk / 2, o.start - 1);  // the walk's frames, regenerated below
    hold(work, placed, p, o.start + walk / 2, walk - walk / 2, plan.overlap);
  }
  // The walk is regenerated with both sides kept.
  GenerateResult result;
  if (walk > 0) {
    EditOptions eo = o;
    eo.text = active_alone ? approach_text_first : approach_text;
    eo.end = o.start + walk;
    eo.approach = false;
    GenerateResult r = pipeline.edit(work, eo, share(progress, 0.5, 0.97, "approach"));
    work = std::move(r.interactions.front());
    add_new(result.warnings, r.warnings);
  }
  if (o.refine && active_alone) {
    // The generation's contacts were closed on its own other person: they are closed again, on the
    // kept one, where the generation makes them.
    RefineOptions r;
    r.first = o.start;
    r.end = o.end;
    r.border_frames = edit_crossfade_frames;
    r.movable = {true, false};
    r.max_root_shift_m = intended_root_shift_m;
    const int64_t shift = o.start + walk - plan.overlap;  // placed frame f is work frame f + shift
    for (ContactWindow w : detect_contacts(placed)) {
      w.first = std::max(w.first + shift, o.start + walk);
      w.last = std::min(w.last + shift, o.end - 1);
      if (w.first <= w.last && (w.person_a == 0 || w.kind != ContactKind::wrist_body)) r.intended.push_back(w);
    }
    work = refine_contacts(work, r);
  }
  work.text = o.text;
  work.reading = placed.reading;
  work.seed = static_cast<int64_t>(o.seed);
  work.validate();
  add_new(result.warnings, alone.warnings);
  result.reading = alone.reading;
  result.interactions.push_back(std::move(work));
  if (progress && !progress(1.0, "done")) throw Cancelled("cancelled by the progress callback at the end");
  out.result = std::move(result);
  return out;
}

}  // namespace hitmm
