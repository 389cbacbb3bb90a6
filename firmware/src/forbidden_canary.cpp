// Deliberately breaks the rules the controller is checked against (heap, exceptions): the
// test firmware_symbols_canary runs the check on this object and expects it to fail, so
// that a check that cannot fail is noticed.
#include <cstdlib>
#include <new>

void* furuta_fw_canary_allocate(std::size_t n) { return std::malloc(n); }
int* furuta_fw_canary_new() { return new int(1); }
