// Test hooks: behaviour that only the test suite switches on, through an environment
// variable read here and nowhere else, never through a parameter file (docs/building.md,
// "Test hooks"). A run's parameters.prm therefore never carries one.
#pragma once

namespace pscreep
{
  /// PSCREEP_TEST_KILL_AFTER_STEPS=n: a 3-D creep run sends itself SIGKILL once it has taken
  /// n steps (unset or 0: never), so that the tests can check --resume and a study's restart
  /// after a hard kill. Throws InputError if the variable is set but not a step count.
  unsigned long test_kill_after_steps();
}  // namespace pscreep
