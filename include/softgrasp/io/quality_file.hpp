#pragma once
/// @file
/// The contacts file of `softgrasp quality` (schema in docs/cli.md): an optional "object"
/// {center, torque_scale} and a list of "contacts" {position, normal, mu, model, e_z, boundary},
/// read into a validated Grasp. The CLI and the Python module's softgrasp.quality() both read
/// through here, so their messages cannot drift apart.

#include <string>

#include <nlohmann/json.hpp>

#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp::io {

/// Reads the contacts file (schema in docs/cli.md). Throws InvalidInput naming file and field.
Grasp read_grasp_file(const std::string& path);

/// The contacts document already parsed (what read_grasp_file does after reading `path`);
/// `file_label` stands for the file in messages ("<file_label>:/contacts/0/mu: ..."). The Python
/// module's softgrasp.quality(dict) goes through here, so it cannot drift from the CLI.
Grasp parse_grasp_json(const nlohmann::json& doc, const std::string& file_label);

}  // namespace softgrasp::io
