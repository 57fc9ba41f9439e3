// cohbench verify — where each verification case's reference comes from.
//
// Every registered case has exactly one class, shown by `cohbench verify --list` (and its --json
// "class" key), so a reader sees at a glance which checks compare against something the code under
// test did not produce:
//   analytic          a closed-form solution, limit or exact identity of the equations;
//   manufactured      a planted solution (forcing or synthetic data) the code must recover;
//   independent       a reference computed by separately written code (another algorithm, a
//                     re-derivation from the paper, Monte Carlo, brute force);
//   peer              numbers from another code or published data;
//   self-consistency  convergence, conservation, reproducibility or bookkeeping of the code
//                     against itself.
#pragma once
#include <string>
#include <vector>

namespace cohbench::verify {

/// The five class names, in the order above.
const std::vector<std::string>& case_class_names();
/// The class of case ID ("V-CON-002" -> "analytic"); empty when the table does not list ID.
std::string case_class(const std::string& id);
/// Every (id, class) pair of the table, sorted by id.
std::vector<std::pair<std::string, std::string>> case_class_table();

}  // namespace cohbench::verify
