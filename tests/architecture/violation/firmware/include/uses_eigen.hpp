// Not built: a firmware header that breaks the layering, for architecture_layering_detects_violations.
#include <Eigen/Dense>
