#pragma once
// The real rigged models the tests run on: Debian's assimp-testmodels and ../shared/models.

#include <ostream>
#include <string>
#include <vector>

namespace test_models {

struct Model {
  std::string label;  // a test-name-safe label, e.g. "X_Testwuson"
  std::string path;   // absolute path
};

// The skinned models named by the core issue, whether or not they exist on this machine.
std::vector<Model> skinned_models();

// Prints the label in test output instead of the struct's bytes.
inline void PrintTo(const Model& model, std::ostream* os) {
  *os << model.label;
}

// skinned_models() plus the unskinned, node-animated glTF InterpolationTest.
std::vector<Model> named_models();

// True when the file exists; tests skip with a message otherwise. A file that exists and does
// not load is a failure, never a skip: a loader regression must not read as "skipped".
bool available(const Model& model);

// True when the file at `path` (absolute) exists; the same rule as for a Model.
bool available(const std::string& path);

// Returns the label of a parameterised test's model (for INSTANTIATE_TEST_SUITE_P names).
std::string label_of(const Model& model);

}  // namespace test_models
