#include "test_hooks.h"

#include "input_error.h"

#include <cstdlib>
#include <string>

namespace pscreep
{
  unsigned long test_kill_after_steps()
  {
    const char *text = std::getenv("PSCREEP_TEST_KILL_AFTER_STEPS");
    if (!text || !*text) return 0;
    char *end = nullptr;
    const unsigned long steps = std::strtoul(text, &end, 10);
    if (*end != '\0' || text[0] == '-')
      throw InputError("PSCREEP_TEST_KILL_AFTER_STEPS = '" + std::string(text) + "' is not a number of steps");
    return steps;
  }
}  // namespace pscreep
