// Not built: a runtime file that breaks the layering, for architecture_layering_detects_violations.
#include <ginac/ginac.h>
