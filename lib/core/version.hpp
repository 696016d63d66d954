#pragma once
// The version of abut (CMake's project version), e.g. for the records a study
// keeps of what produced its results.
namespace abut {

[[nodiscard]] const char* abutVersion();

}  // namespace abut
