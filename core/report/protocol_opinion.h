#pragma once
// Private to core/report: the protocol's opinions and interpretations (ISO/IEC 17025:2017
// 7.8.7), from the session's latest stored "validation" analysis (the stand against the field:
// sigma predicted in service from the dynamic run's H, beside the multisine's and the field
// replay's measured sigma, with E_n) and its latest "prediction" (the wizard's results page: sigma
// predicted for the chosen operating condition beside the stand's and a sea trial's, the lever
// arms). Marked as opinion, not a result of the measurement.
#include <optional>

#include "report/protocol_content.h"

namespace rb::report {

std::optional<Section> opinionSection(const session::SessionReader& reader, const ProtocolTexts& t);

}  // namespace rb::report
