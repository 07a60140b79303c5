// Why the planner's primitive of a step was chosen (sec 10), for steps.csv and the viewer.
#pragma once

namespace aif {

// kNone: the planner did not decide this step (a routine or another controller did).
enum class CommitmentReason { kNone, kNew, kKept, kBetter, kUnsafe };

// steps.csv's word: "" for kNone, then new | kept | better | unsafe.
const char* to_string(CommitmentReason r);

}  // namespace aif
