// The example models of Debian's libcgal-demo, which scripts/setup.sh unpacks
// into build/models.  A test that needs one skips when it is absent, unless
// FEATURE_CURVES_REQUIRE_MODELS is set in the environment (scripts/run_tests.sh
// and CI set it): there a missing model is a failure, not a silent skip.
#ifndef FEATURE_CURVES_TEST_MODELS_H
#define FEATURE_CURVES_TEST_MODELS_H

#include <cstdlib>
#include <fstream>
#include <string>

namespace feature_curves_testing {

inline std::string model_path(const std::string& name)
{
  return std::string(FEATURE_CURVES_MODELS_DIR) + "/" + name;
}

inline bool models_required() { return std::getenv("FEATURE_CURVES_REQUIRE_MODELS") != nullptr; }

} // namespace feature_curves_testing

// In a test body: skips (or fails, when models are required) if `path` cannot be read.
#define FEATURE_CURVES_NEED_MODEL(path)                                                                      \
  do {                                                                                                       \
    if (!std::ifstream(path)) {                                                                              \
      if (feature_curves_testing::models_required()) FAIL() << (path) << " is missing (scripts/setup.sh)";   \
      GTEST_SKIP() << (path) << " is missing (scripts/setup.sh unpacks it)";                                 \
    }                                                                                                        \
  } while (false)

#endif // FEATURE_CURVES_TEST_MODELS_H
