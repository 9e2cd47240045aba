#include "vprbench/core/protocol.h"
#include "vprbench/core/error.h"

namespace vprbench {

Protocol parse_protocol(const std::string& text) {
  if (text == "standard") return Protocol::kStandard;
  if (text == "vprbench") return Protocol::kVprBench;
  throw Error("--protocol: unknown protocol '" + text + "' (expected 'standard' or 'vprbench')");
}

std::string protocol_name(Protocol protocol) { return protocol == Protocol::kVprBench ? "vprbench" : "standard"; }

}  // namespace vprbench
