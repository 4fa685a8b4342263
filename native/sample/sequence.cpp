#include "hitmm/sample/sequence.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/compute_session.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/json_fields.h"
#include "hitmm/text/caption_tokenizer.h"
#include "stance.h"
#include "warning_list.h"

namespace hitmm {

namespace {

const char* persons_name(EditPersons p) {
  return p == EditPersons::both ? "both" : p == EditPersons::first ? "first" : "second";
}

// The first `frames` frames of x, or frames [first, end).
Interaction frames_of(const Interaction& x, int64_t first, int64_t end) {
  Interaction out = x;
  out.joints = x.joints.slice(1, first, end).contiguous();
  out.rotations = x.rotations.slice(1, first, end).contiguous();
  out.contacts = x.contacts.slice(1, first, end).contiguous();
  out.segments.clear();
  return out;
}

// x followed by `frames` copies of its last frame: the stretch an edit regenerates.
Interaction held_on(const Interaction& x, int64_t frames) {
  Interaction out = x;
  const int64_t T = x.n_frames();
  auto hold = [&](const at::Tensor& t) {  // [2, T, ...] -> [2, T + frames, ...]
    auto last = t.slice(1, T - 1, T);
    std::vector<int64_t> reps(static_cast<size_t>(t.dim()), 1);
    reps[1] = frames;
    return at::cat({t, last.repeat(reps)}, 1);
  };
  out.joints = hold(x.joints);
  out.rotations = hold(x.rotations);
  out.contacts = hold(x.contacts);
  return out;
}

void append(Interaction& made, const Interaction& window, int64_t from) {
  const int64_t T = window.n_frames();
  made.joints = at::cat({made.joints, window.joints.slice(1, from, T)}, 1);
  made.rotations = at::cat({made.rotations, window.rotations.slice(1, from, T)}, 1);
  made.contacts = at::cat({made.contacts, window.contacts.slice(1, from, T)}, 1);
}

// Whole-sequence progress: window w of W maps the window's own fraction into its share.
struct SequenceProgress {
  const ProgressCallback& callback;
  int64_t windows = 1, done = 0;
  ProgressCallback window() const {
    if (!callback) return {};
    const double lo = static_cast<double>(done) / static_cast<double>(windows);
    const double share = 1.0 / static_cast<double>(windows);
    const ProgressCallback& cb = callback;
    return [&cb, lo, share](double f, const std::string& stage) {
      return cb(std::min(1.0, lo + share * f), stage == "done" ? "window" : stage);
    };
  }
};

// The options of segment `seed`'s generations and edits: the sequence's sampling, reading and
// refinement.
GenerateOptions generate_options(const SequenceOptions& o, uint64_t seed, const std::string& text, int64_t frames) {
  GenerateOptions go;
  go.text = text;
  go.frames = frames;
  go.seed = seed;
  go.wordnet = o.wordnet;
  go.sampling = o.sampling;
  go.refine = o.refine;
  return go;
}
EditOptions edit_options(const SequenceOptions& o, uint64_t seed, const std::string& text, int64_t start, int64_t end,
                         EditPersons persons) {
  EditOptions eo;
  eo.text = text;
  eo.start = start;
  eo.end = end;
  eo.persons = persons;
  eo.seed = seed;
  eo.wordnet = o.wordnet;
  eo.sampling = o.sampling;
  eo.refine = o.refine;
  eo.approach = false;  // the sequence makes its own approach, before the segment's first window
  return eo;
}

int64_t frames_for(const Pipeline& p, double seconds) { return static_cast<int64_t>(std::llround(seconds * p.fps())); }

// x followed by `first` copies of its last frame and `second` copies of y's first frame: the
// stretch an approach regenerates, its borders' crossfades meeting the frames beside them.
Interaction bridged(const Interaction& x, int64_t first, int64_t second, const Interaction& y) {
  Interaction out = x;
  auto join = [&](const at::Tensor& a, const at::Tensor& b) {  // [2, Ta, ...], [2, Tb, ...]
    std::vector<int64_t> reps(static_cast<size_t>(a.dim()), 1);
    reps[1] = first;
    auto held = a.slice(1, a.size(1) - 1, a.size(1)).repeat(reps);
    reps[1] = second;
    auto coming = b.slice(1, 0, 1).repeat(reps);
    return at::cat({a, held, coming, b}, 1);
  };
  out.joints = join(x.joints, y.joints);
  out.rotations = join(x.rotations, y.rotations);
  out.contacts = join(x.contacts, y.contacts);
  return out;
}

}  // namespace

std::vector<SequenceSegment> read_timeline(const std::string& path) {
  const std::string text = read_file(path, file_limits::config);
  Json list;
  try {
    list = Json::parse(text);
  } catch (const Json::exception& e) {
    throw FormatError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!list.is_array() || list.empty()) {
    throw FormatError(path + ": a timeline is a non-empty array of segments [{\"text\", \"seconds\", \"persons\"}]");
  }
  std::vector<SequenceSegment> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = path + " segment " + std::to_string(i + 1);
    if (!list[i].is_object()) throw FormatError(where + ": must be an object {\"text\", \"seconds\", \"persons\"}");
    FieldReader r(list[i].dump(), where, "timeline");
    SequenceSegment s;
    std::string persons = "both";
    r.text("text", s.text);
    r.real("seconds", s.seconds);
    r.text("persons", persons);
    r.finish();
    if (!list[i].contains("text")) throw FormatError(where + ": \"text\" is missing");
    try {
      s.persons = parse_edit_persons(persons);
    } catch (const InvalidArgument& e) {
      throw FormatError(where + ": " + e.what());
    }
    out.push_back(std::move(s));
  }
  return out;
}

int64_t sequence_context_frames(const Pipeline& pipeline) {
  const int64_t ds = pipeline.frames_per_token();
  const int64_t second = static_cast<int64_t>(std::ceil(pipeline.fps()));
  return ds * ((second + ds - 1) / ds);
}

void SequenceOptions::validate(const Pipeline& pipeline) const {
  if (segments.empty() || static_cast<int64_t>(segments.size()) > max_sequence_segments) {
    throw InvalidArgument("a sequence has " + std::to_string(segments.size()) + " segments: allowed are 1 to " +
                          std::to_string(max_sequence_segments));
  }
  sampling.validate();
  if (seed > max_seed - (segments.size() - 1)) {
    throw InvalidArgument("seed = " + std::to_string(seed) + " is outside the allowed range [0, " +
                          std::to_string(max_seed - (segments.size() - 1)) + "] (segment i takes seed + i, at most 2^63-1)");
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    const SequenceSegment& s = segments[i];
    const std::string where = "segment " + std::to_string(i + 1);
    if (s.text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw InvalidArgument(where + ": text is empty; give what the two people do");
    }
    try {
      check_caption(s.text);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(where + ": text: " + e.what());
    }
    if (!std::isfinite(s.seconds) || s.seconds < 0) {
      throw InvalidArgument(where + ": seconds = " + std::to_string(s.seconds) +
                            " is not allowed: > 0, or 0 to estimate it from the text");
    }
    if (s.seconds > 0 && frames_for(pipeline, s.seconds) < pipeline.min_frames()) {
      throw InvalidArgument(where + ": seconds = " + std::to_string(s.seconds) + " gives " +
                            std::to_string(frames_for(pipeline, s.seconds)) + " frames, fewer than the model's " +
                            std::to_string(pipeline.min_frames()) + " (" +
                            std::to_string(pipeline.min_frames() / pipeline.fps()) + " s)");
    }
    if (i == 0 && s.persons != EditPersons::both) {
      throw InvalidArgument(where + ": persons = " + persons_name(s.persons) +
                            " is not allowed for the first segment (there is nothing to go on from): use both");
    }
  }
}

GenerateResult generate_sequence(const Pipeline& pipeline, const SequenceOptions& o,
                                 const ProgressCallback& progress) {
  const ComputeSession session;  // the windows keep one budget
  o.validate(pipeline);
  const int64_t context = sequence_context_frames(pipeline);
  const int64_t per_window = pipeline.max_frames() - context;  // new frames one window holds
  std::vector<int64_t> frames;
  for (size_t i = 0; i < o.segments.size(); ++i) {
    const auto& s = o.segments[i];
    frames.push_back(s.seconds > 0 ? frames_for(pipeline, s.seconds)
                                   : pipeline.estimate_frames(s.text, o.wordnet, o.seed + i));
  }
  SequenceProgress bar{progress};
  bar.windows = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int64_t first_window = i == 0 ? std::min(frames[0], pipeline.max_frames()) : 0;
    const int64_t rest = frames[i] - first_window;
    const int64_t windows = (rest + per_window - 1) / per_window + (i == 0 ? 1 : 0);
    const bool twice = o.segments[i].persons != EditPersons::both;
    const int64_t approach = i > 0 && !twice ? 2 : 0;  // the text's own generation, the approach
    bar.windows += (twice ? 2 * windows : windows) + approach;
  }

  GenerateResult result;
  Interaction made;
  for (size_t i = 0; i < o.segments.size(); ++i) {
    const SequenceSegment& s = o.segments[i];
    const uint64_t seed = o.seed + i;
    const int64_t begin = i == 0 ? 0 : made.n_frames();
    int64_t left = frames[i];
    if (i == 0) {
      GenerateResult r = pipeline.generate(generate_options(o, seed, s.text, std::min(left, pipeline.max_frames())),
                                           bar.window());
      ++bar.done;
      made = std::move(r.interactions.front());
      result.warnings.insert(result.warnings.end(), r.warnings.begin(), r.warnings.end());
      result.reading = r.reading;
      left -= made.n_frames();
    }
    if (i > 0 && s.persons == EditPersons::both) {
      // The text's own generation says how far apart, and facing how, its persons start; persons
      // standing otherwise first come closer and turn, in a stretch regenerated from
      // approach_text between what is made and that generation (placed halfway between them).
      GenerateOptions go = generate_options(o, seed, s.text, std::min(left, pipeline.max_frames()));
      GenerateResult alone = pipeline.generate(go, bar.window());
      ++bar.done;
      add_new(result.warnings, alone.warnings);
      Interaction own = std::move(alone.interactions.front());
      const Stance now = stance_at(made.joints, made.n_frames() - 1), start = stance_at(own.joints, 0);
      const double turn = facing_change(start, now);
      const int64_t approach = approach_frames(pipeline, now.distance - start.distance, turn, left);
      if (approach > 0) {
        go.frames = std::min(left - approach, pipeline.max_frames());
        own = pipeline.generate(go).interactions.front();
        const Interaction placed = placed_at(own, now);
        const int64_t from = made.n_frames();
        const EditOptions eo = edit_options(o, seed, approach_text, from, from + approach, EditPersons::both);
        GenerateResult r = pipeline.edit(bridged(made, approach / 2, approach - approach / 2, placed), eo, bar.window());
        auto segments = std::move(made.segments);  // an edit returns the motion only
        made = std::move(r.interactions.front());
        made.segments = std::move(segments);
        left -= approach + placed.n_frames();
      }
      ++bar.done;
    }
    while (left > 0) {
      const int64_t step = std::min(left, per_window);
      // What is made so far may be shorter than the context (a first segment under a second):
      // the window keeps what there is, in whole tokens.
      const int64_t ds = pipeline.frames_per_token();
      const int64_t kept = std::min(context, made.n_frames() / ds * ds);
      Interaction window = held_on(frames_of(made, made.n_frames() - kept, made.n_frames()), step);
      auto edit_with = [&](const std::string& text, EditPersons persons) {
        GenerateResult r = pipeline.edit(window, edit_options(o, seed, text, kept, kept + step, persons), bar.window());
        ++bar.done;
        add_new(result.warnings, r.warnings);
        window = std::move(r.interactions.front());
      };
      // The other person goes on as before: the stretch first continues the previous text for both.
      if (s.persons != EditPersons::both) edit_with(o.segments[i - 1].text, EditPersons::both);
      edit_with(s.text, s.persons);
      append(made, window, kept);
      left -= step;
    }
    made.segments.push_back({s.text, begin, made.n_frames(), persons_name(s.persons)});
  }
  made.text = o.segments.front().text;
  for (size_t i = 1; i < o.segments.size(); ++i) made.text += ", then " + o.segments[i].text;
  made.seed = static_cast<int64_t>(o.seed);
  made.validate();
  result.interactions.push_back(std::move(made));
  if (progress && !progress(1.0, "done")) throw Cancelled("cancelled by the progress callback at the end");
  return result;
}

}  // namespace hitmm
