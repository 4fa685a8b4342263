// The edit-accuracy table of `hitmm eval` (evaluation.h): does an edit do what its new text says?
//   new text   for the first edit_accuracy_clips test clips of at least 4 s, a region of 1, 2 or 3 s
//              at the start, the middle or the end is regenerated (both persons, person 1 alone,
//              or person 2 alone) with the caption of the next clip of another kind; the region alone is
//              graded by the evaluator against that caption (R-precision top 3) and, for a contact
//              kind, by whether the kind's defining contact happens inside it, and by whether the
//              edited persons do their defining actions of the new kind (action_specs.h), each by
//              the role it plays (edit_roles.h); beside it, the same captions generated whole at
//              the region's length, graded the same way (the same roles).
//   reaction   person 1 kept from the data, person 2 regenerated over the whole clip from the
//              clip's own caption; graded against the data: top 3, the kind's contact, person 2's
//              defining action, the pelvis distance over time.
// Every edit is also checked to return the frames outside its region exactly as given.
#include <torch/torch.h>

#include <algorithm>
#include <cmath>

#include "evaluation_phases.h"
#include "hitmm/eval/metrics.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/sample/edit_roles.h"

namespace hitmm::evaluation {

namespace {

constexpr int64_t min_clip_frames = 120;
constexpr double region_seconds[] = {1.0, 2.0, 3.0};
constexpr const char* region_places[] = {"start", "middle", "end"};

// The clips graded (indices into the usable clips) and, for each, the usable clip whose caption
// is its new text: the next one (cyclically) of another kind.
struct Plan {
  std::vector<size_t> rows, donors;
};

Plan plan_clips(const Setup& s, int64_t limit) {
  Plan p;
  const size_t n = s.usable.size();
  for (size_t k = 0; k < n && static_cast<int64_t>(p.rows.size()) < limit; ++k) {
    if (s.clips.frames[s.usable[k]] < min_clip_frames) continue;
    const size_t d = next_of_another_kind(s, k);
    if (d == k) continue;
    p.rows.push_back(k);
    p.donors.push_back(d);
  }
  return p;
}

// [first, end) of a region of `frames` placed at the start, middle or end of a clip of T frames.
std::pair<int64_t, int64_t> place_region(const std::string& where, int64_t frames, int64_t T) {
  const int64_t first = where == "start" ? 0 : where == "end" ? T - frames : (T - frames) / 2;
  return {first, first + frames};
}

bool same_outside(const at::Tensor& a, const at::Tensor& b, int64_t first, int64_t end) {
  const int64_t T = a.size(1);
  return a.slice(1, 0, first).equal(b.slice(1, 0, first)) && a.slice(1, end, T).equal(b.slice(1, end, T));
}

double top3_of(const at::Tensor& text, const std::vector<at::Tensor>& features, const Setup& s,
               const EvaluationOptions& o, std::mt19937_64& rng) {
  const auto motion = s.evaluator->embed_motions(features);
  return r_precision(text, motion, std::min<int64_t>(o.batch_size, text.size(0)), rng)[2];
}

struct ContactCount {
  int64_t clips = 0, happened = 0;
  void add(const KindContactSpec* spec, const at::Tensor& joints) {
    if (spec == nullptr) return;
    ++clips;
    happened += measure_contact(joints, *spec).happened ? 1 : 0;
  }
  double rate() const { return clips > 0 ? static_cast<double>(happened) / static_cast<double>(clips) : 0.0; }
};

// The defining actions of the new kind, counted per person; read for the edited persons (both,
// or one alone). A person is graded by the role it plays: the persons trade roles when the
// edit's text makes person 2 the active one (edit_roles.h), person 2 then graded by spec 0.
struct ActionCount {
  std::vector<std::array<int, 2>> per_clip;  // per clip and person: -1 not graded, else 0 / 1 happened
  void add(const KindActionSpecs* specs, const at::Tensor& joints, EditPersons persons, double fps,
           bool traded = false) {
    std::array<int, 2> clip{-1, -1};
    for (int person = 0; specs != nullptr && person < 2; ++person) {
      if ((persons == EditPersons::first && person != 0) || (persons == EditPersons::second && person != 1)) continue;
      const int role = traded ? 1 - person : person;
      if (!(*specs)[static_cast<size_t>(role)]) continue;
      ActionSpec spec = *(*specs)[static_cast<size_t>(role)];
      spec.person = person;
      clip[static_cast<size_t>(person)] = action_happens(joints, spec, fps) ? 1 : 0;
    }
    per_clip.push_back(clip);
  }
  // The persons graded, and the share of them that did it.
  int64_t graded() const {
    int64_t n = 0;
    for (const auto& clip : per_clip) n += (clip[0] >= 0 ? 1 : 0) + (clip[1] >= 0 ? 1 : 0);
    return n;
  }
  double rate() const {
    int64_t done = 0;
    for (const auto& clip : per_clip) done += std::max(clip[0], 0) + std::max(clip[1], 0);
    const int64_t n = graded();
    return n > 0 ? static_cast<double>(done) / static_cast<double>(n) : 0.0;
  }
};

// The rate at which the whole generations (both persons graded, each in its own role) did what
// the edits were graded for: per clip, the roles the edit's persons played.
double whole_rate_for(const ActionCount& whole, const ActionCount& edits, const std::vector<bool>& traded) {
  int64_t n = 0, done = 0;
  for (size_t c = 0; c < edits.per_clip.size() && c < whole.per_clip.size(); ++c) {
    for (size_t person = 0; person < 2; ++person) {
      if (edits.per_clip[c][person] < 0) continue;
      const size_t role = traded[c] ? 1 - person : person;
      if (whole.per_clip[c][role] < 0) continue;
      ++n;
      done += whole.per_clip[c][role];
    }
  }
  return n > 0 ? static_cast<double>(done) / static_cast<double>(n) : 0.0;
}

struct Whole {
  double top3 = 0.0;
  ContactCount contact;
  ActionCount action;  // both persons graded, read for either kind of edit
};

// The new texts generated whole at `frames` frames.
Whole generate_whole(const Setup& s, const EvaluationOptions& o, const Plan& p, const at::Tensor& text,
                     int64_t frames, std::mt19937_64& rng) {
  Whole w;
  std::vector<at::Tensor> features;
  for (size_t c = 0; c < p.rows.size(); ++c) {
    GenerateOptions go;
    go.text = s.clips.captions[s.usable[p.donors[c]]];
    go.frames = frames;
    go.seed = clip_seed(o.seed + 5, 0, s.usable[p.rows[c]]);
    go.sampling = o.sampling;
    go.refine = o.refine;
    go.wordnet = o.wordnet;
    const auto made = s.pipeline.generate(go).interactions.front();
    features.push_back(evaluator_features(made.joints, made.rotations));
    w.contact.add(s.spec(p.donors[c]), made.joints);
    w.action.add(s.action(p.donors[c]), made.joints, EditPersons::both, s.pipeline.fps());
  }
  w.top3 = top3_of(text, features, s, o, rng);
  return w;
}

EditAccuracyRow edit_regions(const Setup& s, const EvaluationOptions& o, const Plan& p, const at::Tensor& text,
                             EditPersons persons, const std::string& where, int64_t frames, const Whole& whole,
                             std::mt19937_64& rng) {
  EditAccuracyRow row;
  row.persons = persons == EditPersons::both ? "both" : persons == EditPersons::first ? "first" : "second";
  row.where = where;
  row.seconds = static_cast<double>(frames) / s.pipeline.fps();
  row.clips = static_cast<int64_t>(p.rows.size());
  std::vector<at::Tensor> features;
  ContactCount contact;
  ActionCount action;
  std::vector<bool> traded;
  double seams = 0.0;
  for (size_t c = 0; c < p.rows.size(); ++c) {
    const size_t i = s.usable[p.rows[c]];
    const auto source = Interaction::from_joints(s.clips.joints[i], s.clips.captions[i], -1, s.pipeline.fps());
    const auto [first, end] = place_region(where, frames, s.clips.frames[i]);
    EditOptions eo;
    eo.text = s.clips.captions[s.usable[p.donors[c]]];
    eo.start = first;
    eo.end = end;
    eo.persons = persons;
    eo.seed = clip_seed(o.seed + 4, 0, i);
    eo.sampling = o.sampling;
    eo.refine = o.refine;
    eo.wordnet = o.wordnet;
    const auto edited = s.pipeline.edit(source, eo).interactions.front();
    const auto region = edited.joints.slice(1, first, end);  // [2, frames, 22, 3]
    features.push_back(evaluator_features(region, edited.rotations.slice(1, first, end)));
    contact.add(s.spec(p.donors[c]), region);
    traded.push_back(edit_roles(eo.text).swap);
    action.add(s.action(p.donors[c]), region, persons, s.pipeline.fps(), traded.back());
    seams += seam_ratio(edited.joints, first, end);
    row.outside_unchanged = row.outside_unchanged && same_outside(edited.joints, source.joints, first, end);
  }
  row.top3 = top3_of(text, features, s, o, rng);
  row.whole_top3 = whole.top3;
  row.contact_clips = contact.clips;
  row.contact_rate = contact.rate();
  row.whole_contact_rate = whole.contact.rate();
  row.action_gradings = action.graded();
  row.action_rate = action.rate();
  row.whole_action_rate = whole_rate_for(whole.action, action, traded);
  row.seam_jerk_ratio = seams / static_cast<double>(std::max<size_t>(1, p.rows.size()));
  return row;
}

EditAccuracyRow reactions(const Setup& s, const EvaluationOptions& o, const Plan& p, std::mt19937_64& rng) {
  EditAccuracyRow row;
  row.persons = "reaction";
  row.where = "whole";
  std::vector<at::Tensor> features;
  std::vector<double> pelvis;
  std::vector<int64_t> rows;
  ContactCount made_contact, data_contact;
  ActionCount made_action, data_action;
  double seconds = 0.0;
  for (size_t c = 0; c < p.rows.size(); ++c) {
    const size_t k = p.rows[c], i = s.usable[k];
    const auto source = Interaction::from_joints(s.clips.joints[i], s.clips.captions[i], -1, s.pipeline.fps());
    EditOptions eo;
    eo.text = s.clips.captions[i];
    eo.start = 0;
    eo.end = s.clips.frames[i];
    eo.persons = EditPersons::second;
    eo.seed = clip_seed(o.seed + 6, 0, i);
    eo.sampling = o.sampling;
    eo.refine = o.refine;
    eo.wordnet = o.wordnet;
    const auto edited = s.pipeline.edit(source, eo).interactions.front();
    features.push_back(evaluator_features(edited.joints, edited.rotations));
    made_contact.add(s.spec(k), edited.joints);
    data_contact.add(s.spec(k), s.clips.joints[i]);
    made_action.add(s.action(k), edited.joints, EditPersons::second, s.pipeline.fps());
    data_action.add(s.action(k), s.clips.joints[i], EditPersons::second, s.pipeline.fps());
    pelvis.push_back(grade_interaction(edited.joints, s.clips.joints[i], s.kinds[k], s.spec(k)).pelvis_error_m);
    row.outside_unchanged = row.outside_unchanged && edited.joints[0].equal(source.joints[0]);
    rows.push_back(static_cast<int64_t>(k));
    seconds += static_cast<double>(s.clips.frames[i]) / s.pipeline.fps();
  }
  const auto text = s.text.index_select(0, torch::tensor(rows));  // [N, E]
  row.clips = static_cast<int64_t>(rows.size());
  row.seconds = seconds / static_cast<double>(std::max<int64_t>(1, row.clips));
  row.top3 = top3_of(text, features, s, o, rng);
  const auto gt = s.gt.index_select(0, torch::tensor(rows));
  row.whole_top3 = r_precision(text, gt, std::min<int64_t>(o.batch_size, text.size(0)), rng)[2];
  row.contact_clips = made_contact.clips;
  row.contact_rate = made_contact.rate();
  row.whole_contact_rate = data_contact.rate();
  row.action_gradings = made_action.graded();
  row.action_rate = made_action.rate();
  row.whole_action_rate = data_action.rate();
  row.pelvis_error_cm = 100.0 * quantile(pelvis, 0.5);
  row.seam_jerk_ratio = 1.0;
  return row;
}

}  // namespace

size_t next_of_another_kind(const Setup& s, size_t k) {
  const size_t n = s.usable.size();
  for (size_t step = 1; step < n; ++step) {
    if (s.kinds[(k + step) % n] != s.kinds[k]) return (k + step) % n;
  }
  return k;
}

std::vector<EditAccuracyRow> grade_edit_accuracy(const Setup& s, const EvaluationOptions& o, std::mt19937_64& rng,
                                                 const Say& say) {
  const Plan p = plan_clips(s, o.edit_accuracy_clips);
  std::vector<EditAccuracyRow> out;
  if (p.rows.size() < 3) return out;
  std::vector<int64_t> donors(p.donors.begin(), p.donors.end());
  const auto text = s.text.index_select(0, torch::tensor(donors));  // [N, E] the new texts
  for (double seconds : region_seconds) {
    const auto frames = static_cast<int64_t>(std::llround(seconds * s.pipeline.fps()));
    const Whole whole = generate_whole(s, o, p, text, frames, rng);
    for (EditPersons persons : {EditPersons::both, EditPersons::first, EditPersons::second}) {
      for (const char* where : region_places) {
        out.push_back(edit_regions(s, o, p, text, persons, where, frames, whole, rng));
        const auto& r = out.back();
        say("edit accuracy " + r.persons + " " + r.where + " " + std::to_string(seconds) + " s: top-3 " +
            std::to_string(r.top3) + " (whole " + std::to_string(r.whole_top3) + "), contact " +
            std::to_string(r.contact_rate) + " (whole " + std::to_string(r.whole_contact_rate) + "), action " +
            std::to_string(r.action_rate) + " (whole " + std::to_string(r.whole_action_rate) + ")");
      }
    }
  }
  out.push_back(reactions(s, o, p, rng));
  say("reactions: top-3 " + std::to_string(out.back().top3) + " (data " + std::to_string(out.back().whole_top3) +
      "), contact " + std::to_string(out.back().contact_rate) + " (data " +
      std::to_string(out.back().whole_contact_rate) + "), action " + std::to_string(out.back().action_rate) +
      " (data " + std::to_string(out.back().whole_action_rate) + ")");
  return out;
}

}  // namespace hitmm::evaluation
