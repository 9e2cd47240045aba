#pragma once
#include <string>

namespace vprbench {

// Which metric definitions: the original code's, quirks included, or the corrected ones (docs/metrics.md).
// A run passes it explicitly (metrics options, a technique's run context); nothing stores it.
enum class Protocol { kStandard, kVprBench };
Protocol parse_protocol(const std::string& text);  // "standard" | "vprbench"; throws vprbench::Error
std::string protocol_name(Protocol protocol);

}  // namespace vprbench
