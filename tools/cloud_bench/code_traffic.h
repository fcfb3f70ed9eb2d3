#pragma once
// What one CA step reads of the threshold codes, for the copy baseline to
// move no more bytes than the step does.
#include <cstddef>
#include <cstdint>

#include "modules/clouds/sim/ca_config.h"
#include "modules/clouds/sim/ca_state.h"
#include "modules/clouds/sim/grid.h"
#include "modules/clouds/sim/probability_field.h"

namespace bench {

// Bytes of the growth and extinction code buffers that step `step` from
// `state` touches, in whole 64-byte lines (what memory moves on a CPU): the
// step fetches the code of each random-event candidate (caCandidates), so
// this follows ca_step.comp's candidate masks (the same caNeed* and caCandidates). The cloud must have no wind
// (std::logic_error otherwise): the benchmark's default cloud has none.
std::size_t codeBytesRead(const clouds::CaState& state, const clouds::CaConfig& config,
                          const clouds::ProbabilityField& field, const clouds::BitLayout& layout, uint32_t step);

}  // namespace bench
