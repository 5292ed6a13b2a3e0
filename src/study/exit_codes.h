// The exit codes of shearbox's commands (README "Exit codes").
#pragma once

namespace shearbox::study {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumericalFailure = 3;
// `shearbox sweep`: some members failed (the others ran).
inline constexpr int kExitMembersFailed = 4;
// An exception no command expected (out of memory, a logic error): a bug, not bad input (70 is
// EX_SOFTWARE of sysexits.h).
inline constexpr int kExitInternalError = 70;

}  // namespace shearbox::study
