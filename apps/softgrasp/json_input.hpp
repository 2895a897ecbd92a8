#pragma once
/// @file
/// The CLI's JSON field readers: those of softgrasp_io (softgrasp/io/json_fields.hpp), shared
/// with the scene reader so that every file gets the same "file:/pointer: what" messages.

#include "softgrasp/io/json_fields.hpp"

namespace softgrasp::cli {

using io::JsonPath;
using io::read_finite_number;
using io::read_json_file;
using io::read_string;
using io::read_vec3;
using io::reject_unknown_members;
using io::require_member;

}  // namespace softgrasp::cli
