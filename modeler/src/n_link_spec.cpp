// make_n_link_spec: YAML text of an n-link rotary pendulum, laid out like the examples.
//
// Physical data: the thesis's arm (m1 0.5 kg, a0 0.3 m, d0 0.1 m, b1 0.1 N·m·s/rad) and
// motor; pendulum link k is a slender bar along its frame's x axis, its length and mass
// taken from the tables below (decreasing towards the tip, as a real stacked pendulum would
// be built), its centre of mass at its middle, viscous friction 0.01 N·m·s/rad per joint,
// 1024-count encoders on every joint.
#include "furuta/modeler/n_link_spec.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace furuta {
namespace {

constexpr int kMaxLinks = 12;
// Pendulum link k (1-based) at index k-1: mass in kg, length in m, pivot to COM in m.
const char* const kMass[kMaxLinks] = {"0.2",   "0.14",  "0.1",   "0.07",  "0.05",   "0.035",
                                      "0.025", "0.018", "0.013", "0.009", "0.0065", "0.0045"};
const char* const kLength[kMaxLinks] = {"0.6", "0.5", "0.4",  "0.35", "0.3",  "0.25",
                                        "0.2", "0.18", "0.16", "0.14", "0.12", "0.1"};
const char* const kCom[kMaxLinks] = {"0.3", "0.25", "0.2",  "0.175", "0.15", "0.125",
                                     "0.1", "0.09", "0.08", "0.07",  "0.06", "0.05"};

struct Param {
  std::string name, value, unit, description;
};

std::string num(int k) { return std::to_string(k); }

// One "  NAME: {value: ..., unit: ..., description: ...}" line, names padded to `width`.
std::string param_line(const Param& p, std::size_t width) {
  std::string line = "  " + p.name + ":" + std::string(width - p.name.size() + 1, ' ');
  // Flow-mapping text must be quoted when it holds YAML indicators (a comma ends the value).
  const bool quote = p.description.find_first_of(",:{}[]#") != std::string::npos;
  const std::string description = quote ? "\"" + p.description + "\"" : p.description;
  return line + "{value: " + p.value + ", unit: " + p.unit + ", description: " + description +
         "}\n";
}

}  // namespace

std::string make_n_link_spec(int pendulum_links) {
  if (pendulum_links < 1 || pendulum_links > kMaxLinks) {
    throw std::invalid_argument("make_n_link_spec: pendulum_links must be in 1.." +
                                num(kMaxLinks) + ", got " + num(pendulum_links));
  }
  const int n = pendulum_links;

  // Parameters in the examples' order: g, masses, arm geometry, link geometry, friction,
  // inertias. Link k has mass m<k+1>, length a<k>, COM l<k>, friction b<k+1>, inertia I<k+1>.
  std::vector<Param> params = {{"g", "9.81", "m/s^2", "gravitational acceleration"},
                               {"m1", "0.5", "kg", "arm mass"}};
  for (int k = 1; k <= n; ++k)
    params.push_back({"m" + num(k + 1), kMass[k - 1], "kg", "pendulum link " + num(k) + " mass"});
  params.push_back({"a0", "0.3", "m",
                    "arm length from the motor axis to the pendulum pivot (arm is 2*a0 long, "
                    "balanced)"});
  params.push_back({"d0", "0.1", "m", "height of the pendulum pivot above the arm"});
  for (int k = 1; k <= n; ++k) {
    params.push_back({"a" + num(k), kLength[k - 1], "m", "pendulum link " + num(k) + " length"});
    params.push_back({"l" + num(k), kCom[k - 1], "m",
                      "pendulum link " + num(k) + " pivot to centre of mass"});
  }
  params.push_back({"b1", "0.1", "N*m*s/rad", "arm viscous friction"});
  for (int k = 1; k <= n; ++k)
    params.push_back({"b" + num(k + 1), "0.01", "N*m*s/rad",
                      "pendulum joint " + num(k) + " viscous friction"});
  params.push_back({"I1", "\"m1*(2*a0)^2/12\"", "kg*m^2", "arm inertia about its centre of mass"});
  for (int k = 1; k <= n; ++k)
    params.push_back({"I" + num(k + 1), "\"m" + num(k + 1) + "*a" + num(k) + "^2/12\"", "kg*m^2",
                      "pendulum link " + num(k) + " inertia about its centre of mass"});
  std::size_t width = 0;
  for (const Param& p : params) width = std::max(width, p.name.size());

  std::string out;
  out += "# Rotary (Furuta) pendulum with " + num(n) + " pendulum link" + (n > 1 ? "s" : "") +
         ", written by make_n_link_spec(" + num(n) + ").\n";
  out += "# Slender bars along their frames' x axes; theta = 0 is upright for every link.\n";
  out += "name: furuta_chain" + num(n) + "\n";
  out += "description: Rotary inverted pendulum with " + num(n) + " pendulum link" +
         (n > 1 ? "s" : "") + " (slender bars)\n";
  out += "convention: standard\n";
  out += "gravity: g\n";
  out += "parameters:\n";
  for (const Param& p : params) out += param_line(p, width);

  out += "dh:\n";
  out += "  - name: theta1\n"
         "    type: revolute\n"
         "    actuated: true\n"
         "    a: a0\n"
         "    alpha: -90deg\n"
         "    friction: b1\n"
         "    link: {mass: m1, com: [-a0, 0, 0], inertia: {xx: 0, yy: I1, zz: I1}}\n";
  out += "  - name: pivot\n"
         "    type: fixed\n"
         "    a: d0\n"
         "    alpha: -90deg\n"
         "    theta: -90deg\n";
  for (int k = 1; k <= n; ++k) {
    const std::string j = num(k + 1), s = num(k);
    out += "  - name: theta" + j + "\n";
    out += "    type: revolute\n";
    out += "    a: a" + s + "\n";
    out += "    friction: b" + j + "\n";
    out += "    link: {mass: m" + j + ", com: [\"l" + s + " - a" + s + "\", 0, 0], inertia: {xx: 0, yy: I" +
           j + ", zz: I" + j + "}}\n";
  }

  out += "sensors:\n";
  for (int k = 1; k <= n + 1; ++k) out += "  - {joint: theta" + num(k) + ", counts_per_rev: 1024}\n";
  out += "actuator:\n"
         "  joint: theta1\n"
         "  torque_limit: 5\n"
         "  motor: {kt: 0.03757, resistance: 0.064, kv: 254, supply_voltage: 24, "
         "no_load_current: 3.4}\n";
  return out;
}

}  // namespace furuta
