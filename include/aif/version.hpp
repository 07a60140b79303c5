// What build of aif made a result: `aif --version`, and "aif_version" / "aif_commit" in
// summary.json (aif run) and run.json (aif eval). The commit is read from git when the build
// runs (cmake/source_commit.cmake), so it is constant within one build and outputs stay
// byte-identical for the same config and seed.
#pragma once

namespace aif {

// The project version, "0.1.0" (CMakeLists.txt's project()).
const char* version();
// The git commit the sources were built from (40 hex digits, "-dirty" appended when tracked files
// had changes), or "unknown" when the build was not made from a git checkout.
const char* source_commit();

}  // namespace aif
