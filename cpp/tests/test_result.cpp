#include <doctest/doctest.h>

#include <cstring>
#include <fuzzyarm/core/result.hpp>

using fuzzyarm::Error;
using fuzzyarm::ErrorKind;

TEST_CASE("Error formats names and numbers without printf") {
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, "mass ", 3, " = ", -1.5).message(),
                    "mass 3 = -1.5") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, 2.5e-7).message(), "2.5e-7") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, 0.001).message(), "0.001") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, 123456.0).message(), "123456") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, 1.0 / 3.0).message(), "0.3333333") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, std::nan("")).message(), "nan") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, -0.0 - 1e300 * 1e10).message(), "-inf") == 0);
  CHECK(std::strcmp(Error::make(ErrorKind::invalid_value, 0.0).message(), "0") == 0);
}

TEST_CASE("Result holds either a value or an error") {
  fuzzyarm::Result<int> good(4);
  REQUIRE(good.ok());
  CHECK(*good == 4);
  fuzzyarm::Result<int> bad(Error::make(ErrorKind::parse_error, "bad"));
  CHECK_FALSE(bad.ok());
  CHECK(std::strcmp(bad.error().message(), "bad") == 0);
  CHECK(bad.error().kind() == ErrorKind::parse_error);
}

TEST_CASE("Error: a default Error has kind none and no text; every kind has its own name") {
  const Error e;
  CHECK(e.kind() == ErrorKind::none);
  CHECK(e.empty());
  const fuzzyarm::Status ok = fuzzyarm::Status::success();
  CHECK(ok.error().kind() == ErrorKind::none);
  for (int a = 0; a < fuzzyarm::kErrorKindCount; ++a) {
    const char* name = fuzzyarm::error_kind_name(static_cast<ErrorKind>(a));
    CHECK(std::strcmp(name, "unknown") != 0);
    for (int b = 0; b < a; ++b)
      CHECK(std::strcmp(name, fuzzyarm::error_kind_name(static_cast<ErrorKind>(b))) != 0);
  }
  CHECK(std::strcmp(fuzzyarm::error_kind_name(static_cast<ErrorKind>(fuzzyarm::kErrorKindCount)),
                    "unknown") == 0);
}

TEST_CASE("Error truncates instead of overflowing") {
  Error e;
  for (int i = 0; i < 100; ++i) e.append("0123456789");
  CHECK(std::strlen(e.message()) == Error::kCapacity - 1);
}
