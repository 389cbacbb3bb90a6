// Uses the installed furuta::modeler (GiNaC, yaml-cpp and fmt behind it): loads
// examples/furuta_single.yaml, turns it into a numeric chain and checks the shipped
// furuta_single model against the runtime's Newton–Euler/CRBA dynamics of that chain.
// Exit code 1 if the check fails.
#include <furuta/modeler/spec.hpp>
#include <furuta/tools/dh_table_from_spec.hpp>
#include <furuta/runtime/dynamics/rigid_body_model.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "furuta_single.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s furuta_single.yaml\n", argv[0]);
    return 2;
  }
  const furuta::ModelSpec spec = furuta::load_spec(argv[1]);
  const furuta::RigidBodyModel reference(furuta::to_dh_table(spec));
  furuta::RigidBodyData data(reference);
  const furuta_single::Parameters p;
  const double x[4] = {0.7, -0.2, 2.4, 1.6};
  const double u = -0.4;
  double xdot[4], xdot_ref[4];
  furuta_single::dynamics(x, &u, p, xdot);
  reference.state_derivative(data, x, &u, xdot_ref);
  double worst = 0;
  for (int i = 0; i < 4; ++i)
    worst = std::max(worst, std::abs(xdot[i] - xdot_ref[i]) / (1 + std::abs(xdot_ref[i])));
  std::printf("spec %s: %d joints; furuta_single vs its numeric chain: worst relative "
              "difference %.2e %s\n",
              spec.name.c_str(), reference.num_joints(), worst, worst < 1e-10 ? "ok" : "FAILED");
  return worst < 1e-10 ? 0 : 1;
}
