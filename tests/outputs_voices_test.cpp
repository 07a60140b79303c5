// steps.csv places a voice's J_<name> column by its name: the paper's five before J_total (in
// the planner's order), every other voice after `commitment` and `object_entropy`, whether planner.voices lists it or
// Python adds it; candidates.csv follows the planner's order throughout.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "aif/outputs.hpp"
#include "aif/planner.hpp"
#include "aif/voice_registry.hpp"

namespace aif {
namespace {

class Extra final : public ParamVoice<VoiceParams> {
 public:
  explicit Extra(std::string name) : ParamVoice(std::move(name), VoiceParams{}) {}
  double score(const Rollout&, const PlanningContext&) const override { return 0.0; }
};

const std::string kFront =
    "step,t,phase,x,y,theta,v,omega,v_cmd,omega_cmd,blocked,policy,has_object,goal_x,goal_y,"
    "goal_dist,goal_bearing,min_ray,touch";

TEST(OutputsVoices, DefaultColumnsAreThePapersFive) {
  const Config cfg;
  const Planner p(cfg, make_primitives(cfg.primitives));
  EXPECT_EQ(steps_csv_header(p),
            kFront + ",J_goal,J_safety,J_epistemic,J_efficiency,J_memory,J_total,a_v,b_v,a_w,b_w,"
                     "d_turn,commitment,object_entropy\n");
}

TEST(OutputsVoices, ColumnsFollowNamesNotPositions) {
  VoiceRegistry registry = builtin_voices();
  registry.add("listed", [](const Config&) { return std::make_unique<Extra>("listed"); });
  Config cfg;
  cfg.planner.voices = {"listed", "memory", "goal"};
  Planner p(cfg, make_primitives(cfg.primitives), registry);
  p.add_voice(std::make_unique<Extra>("added"));
  EXPECT_EQ(steps_csv_header(p), kFront + ",J_memory,J_goal,J_total,a_v,b_v,a_w,b_w,d_turn,"
                                          "commitment,object_entropy,J_listed,J_added\n");
  EXPECT_EQ(candidates_csv_header(p),
            "step,candidate,primitive,v_cmd,omega_cmd,raw_listed,raw_memory,raw_goal,raw_added,"
            "J_listed,J_memory,J_goal,J_added,J_total,chosen\n");

  // A planned row puts each weighted term under its own name.
  StepRecord r;
  r.planned = true;
  r.policy = "forward";
  r.primitive = 0;
  r.commitment = CommitmentReason::kNew;
  r.voice_terms = {1.0, 2.0, 3.0, 4.0};  // listed, memory, goal, added
  r.total = 10.0;
  r.model = MotionParams{0.5, 0.5, 0.5, 0.5, 0.5};
  r.object_entropy = 7.5;
  std::string row;
  append_steps_csv_row(row, r, p);
  EXPECT_NE(row.find(",0,2,3,10,0.5,0.5,0.5,0.5,0.5,new,7.5,1,4\n"), std::string::npos) << row;
}

}  // namespace
}  // namespace aif
