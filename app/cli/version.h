#pragma once

namespace qs::app {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace qs::app
