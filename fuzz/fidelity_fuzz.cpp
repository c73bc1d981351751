// Fuzzes explorer::read_fidelity: a fidelity YAML; what it accepts must pass validate().
#include <stdexcept>

#include "fpx/explorer/sim/fidelity.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_fidelity(std::string_view input) {
  const std::string path = scratch().write("fidelity.yaml", input);
  expect_success_or_input_error([&] {
    const explorer::FidelityConfig fidelity = explorer::read_fidelity(path);
    try {
      fidelity.validate();
    } catch (const std::invalid_argument& e) {
      check(false, std::string("accepted an invalid fidelity: ") + e.what());
    }
  });
}

}  // namespace fpx::fuzz
