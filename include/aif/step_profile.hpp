// Where an agent step's time goes, part by part: what `aif bench` reports as shares
// (docs/benchmarks.md). An Episode given a profile (Episode::set_profile) adds each part's
// wall-clock time to it; without one, each timer costs a null test. Timing never changes what
// the episode does.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace aif {

enum class StepPart {
  kRays,      // the range rays (World::cast_fan, sec 5)
  kMap,       // the belief's map and visit memory (sec 6)
  kField,     // the navigator's distance field following the map (infer; its searches run
              // inside the goal voice's questions, under planner)
  kPlanner,   // a planned step: rollouts and voices, commitment (secs 8-10)
  kRoutines,  // a step of a scripted routine: grasp, disengagement, escape (secs 11-12)
  kSweep,     // the motion check (sec 4.2)
  kPhysics,   // placing the robot's bodies and Bullet's dynamics step
  kLogging,   // recording the step's row (steps.csv), when the caller logs
  kCount
};

inline constexpr std::array<const char*, static_cast<std::size_t>(StepPart::kCount)>
    kStepPartNames = {"rays", "map", "field", "planner", "routines", "sweep", "physics", "logging"};

struct StepProfile {
  using Clock = std::chrono::steady_clock;
  std::array<double, static_cast<std::size_t>(StepPart::kCount)> seconds{};  // per part

  // Inside the planner part (Planner::evaluate, which times them when given the profile): the
  // rollouts, and each voice (its prepare() and its scores of every candidate), by voice name,
  // in the order the names were first timed (the planner's, unless a voice was enabled later).
  // A voice's time includes what its questions compute lazily: for the navigator's goal voice,
  // the distance field's search.
  struct VoiceTime {
    std::string name;
    double seconds = 0.0;
  };
  double rollout_seconds = 0.0;
  std::vector<VoiceTime> voice_seconds;

  void add(StepPart part, Clock::time_point since) {
    seconds[static_cast<std::size_t>(part)] += since_seconds(since);
  }
  // Adds `t` seconds to the voice named `name`, looked for first at `hint` (its place among the
  // enabled voices, where it is unless a voice was enabled or disabled since the first step).
  void add_voice(std::size_t hint, const std::string& name, double t) {
    if (hint >= voice_seconds.size() || voice_seconds[hint].name != name) {
      hint = 0;
      while (hint < voice_seconds.size() && voice_seconds[hint].name != name) ++hint;
      if (hint == voice_seconds.size()) voice_seconds.push_back({name, 0.0});
    }
    voice_seconds[hint].seconds += t;
  }
  static double since_seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }
  double sum() const {
    double t = 0.0;
    for (double s : seconds) t += s;
    return t;
  }
};

// Adds the time from construction to destruction to `part` of `profile` (if any).
class PartTimer {
 public:
  PartTimer(StepProfile* profile, StepPart part) : profile_(profile), part_(part) {
    if (profile_) start_ = StepProfile::Clock::now();
  }
  ~PartTimer() {
    if (profile_) profile_->add(part_, start_);
  }
  PartTimer(const PartTimer&) = delete;
  PartTimer& operator=(const PartTimer&) = delete;

 private:
  StepProfile* profile_;
  StepPart part_;
  StepProfile::Clock::time_point start_{};
};

}  // namespace aif
