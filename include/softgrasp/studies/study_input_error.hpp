#pragma once
/// @file
/// The input error of a study: an InvalidInput whose message is "<field>: <what>", with the
/// request field kept apart so that a front end can name it its own way (the CLI maps
/// "finger.file" to --finger, Python shows the field as it is).

#include <string>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {

/// Invalid study input found while validating or building the model (a file that cannot be read
/// or meshed, a contact zone too finely resolved, a cylinder axis along the contact normal).
class StudyInputError : public InvalidInput {
 public:
  /// `field`: the request field, e.g. "finger.file"; `what`: what is wrong, with the values.
  StudyInputError(std::string field, std::string what);
  /// The request field named first in the message, e.g. "resolution".
  const std::string& field() const { return field_; }
  /// The message without the "<field>: " prefix.
  const std::string& detail() const { return detail_; }

 private:
  std::string field_;
  std::string detail_;
};

}  // namespace softgrasp::studies
