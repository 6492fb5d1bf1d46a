// Fixture for the core_purity_detects_violation test: a core file that includes GL must be refused.
#include <GL/gl.h>
