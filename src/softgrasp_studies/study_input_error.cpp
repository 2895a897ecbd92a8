#include "softgrasp/studies/study_input_error.hpp"

#include <utility>

namespace softgrasp::studies {

StudyInputError::StudyInputError(std::string field, std::string what)
    : InvalidInput(field + ": " + what), field_(std::move(field)), detail_(std::move(what)) {}

}  // namespace softgrasp::studies
