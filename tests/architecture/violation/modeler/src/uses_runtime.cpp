// Not built: a modeler file that breaks the layering, for architecture_layering_detects_violations.
#include "furuta/runtime/model/model.hpp"
