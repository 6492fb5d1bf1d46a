#include "hyposcope/base/result.hpp"

namespace hyposcope {

const char* errorKindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Io: return "io error";
    case ErrorKind::Parse: return "parse error";
    case ErrorKind::Invalid: return "invalid input";
    case ErrorKind::TooLarge: return "too large";
    case ErrorKind::Unsupported: return "unsupported";
    case ErrorKind::Version: return "unknown version";
    case ErrorKind::Corrupt: return "corrupt data";
  }
  return "error";
}

}  // namespace hyposcope
