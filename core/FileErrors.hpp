#pragma once
/// \file The two ways a file lets a run down, as errors the command line tells apart.
///
/// A file that riser is given and cannot use (BadFile) is bad input: `riser` exits 2 and
/// nothing is written. A file riser cannot write (WriteError: disk full, a file-size limit,
/// an I/O error) ends a run as failed: `riser` exits 1 and keeps what was written before.
/// Both messages name the file.

#include <stdexcept>

namespace riser::core {

/// A file given to riser (a checkpoint, a run.h5) that cannot be used: missing, truncated,
/// damaged (an HDF5 checksum fails), not a file of the kind it should be, or of a format
/// version this riser does not read.
class BadFile : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writing an output file failed, or would fail (too little space reserved ahead).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace riser::core
