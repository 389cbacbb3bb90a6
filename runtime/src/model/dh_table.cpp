#include "furuta/runtime/model/dh_table.hpp"

#include <algorithm>

namespace furuta {

int DhTable::num_joints() const {
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const ChainRow& r) { return r.revolute; }));
}

int DhTable::num_inputs() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const ChainRow& r) {
    return r.revolute && r.actuated;
  }));
}

}  // namespace furuta
