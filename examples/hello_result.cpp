// Smallest consumer of the installed package: checks the headers and the error type. A factory's
// Result carries an Error with a kind to branch on and a message to print.
#include <cstdio>
#include <fuzzyarm/core/result.hpp>

int main() {
  const auto e = fuzzyarm::Error::make(fuzzyarm::ErrorKind::invalid_value, "installed fuzzyarm works: ", 42);
  std::printf("%s (kind %s)\n", e.message(), fuzzyarm::error_kind_name(e.kind()));
  return e.kind() == fuzzyarm::ErrorKind::invalid_value ? 0 : 1;
}
