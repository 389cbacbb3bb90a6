// The firmware-in-the-loop harness's entry point, the same on the host and the target:
// main's status is the verdict (0: the pendulum ended balanced).
#include "fil.hpp"

int main() { return furuta_fil::run(); }
