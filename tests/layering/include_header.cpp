// Compiled by ctest in the place of one layer (CMakeLists.txt, "Layering"): includes the header
// SHEARBOX_LAYERING_HEADER with that layer's include roots. An allowed include must compile; a
// forbidden one must fail because the header is not found.
#include SHEARBOX_LAYERING_HEADER
