#!/usr/bin/env python3
"""The layering of docs/architecture.md, checked on every #include of the libraries' sources.

Usage: check_layers.py SOURCE_DIR. Exit 0 when every include of include/ and src/ goes to an allowed
module (and the public headers of the core expose no third-party type but Eigen); otherwise one
line per violation ("FILE:LINE: module A may not include B (softgrasp/B/x.hpp)") and exit 1.
"""
import os
import re
import sys

# module → the modules it may include (its own always allowed). The core library's modules first,
# lowest layer first; then the file formats (io) and the studies on top of both.
FEM_BELOW_CONTACT = {"core", "fem/mesh", "fem/material", "fem/linalg"}
ALLOWED = {
    "core": set(),
    "geometry": {"core"},
    "contact": {"core", "geometry"},
    "wrench": {"core", "geometry", "contact"},
    "object": {"core", "geometry"},
    "fem/mesh": {"core"},
    "fem/linalg": {"core"},
    "fem/material": {"core", "fem/mesh"},
    "fem/contact": FEM_BELOW_CONTACT,
    "fem/friction": FEM_BELOW_CONTACT | {"fem/contact"},
    "fem/fingertip": FEM_BELOW_CONTACT | {"fem/contact"},
    "fem/tissue": FEM_BELOW_CONTACT | {"fem/contact", "fem/friction", "fem/fingertip"},
}
FEM = {m for m in ALLOWED if m.startswith("fem/")}
ALLOWED["hand"] = {"core", "geometry", "object"} | FEM
ALLOWED["grasp"] = {"core", "geometry", "contact", "wrench", "object", "hand"} | FEM
CORE_LIBRARY = set(ALLOWED)
ALLOWED["io"] = set(CORE_LIBRARY)
ALLOWED["studies"] = CORE_LIBRARY | {"io"}

# third-party headers a public header of the core library may include (io and studies may add
# their own parsers' types only where documented: io's JSON field readers use nlohmann::json)
PUBLIC_THIRD_PARTY = re.compile(r"^(Eigen/|unsupported/Eigen/)")
PUBLIC_EXTRA = {"io": re.compile(r"^nlohmann/")}
STD_HEADER = re.compile(r"^[a-z_0-9]+$|^c[a-z]+$")


def module_of(rel):
    """The module of a path under include/softgrasp/ or src/softgrasp*/, or None."""
    parts = rel.split("/")
    if parts[0] == "src" and parts[1] == "softgrasp_io":
        return "io"
    if parts[0] == "src" and parts[1] == "softgrasp_studies":
        return "studies"
    if parts[1] != "softgrasp" or len(parts) < 4:
        return None
    if parts[2] == "fem":
        return "fem/" + parts[3] if len(parts) > 4 else None
    return parts[2]


def main(source_dir):
    violations = []
    for top in ("include", "src"):
        for folder, _, files in os.walk(os.path.join(source_dir, top)):
            for name in sorted(files):
                if not name.endswith((".hpp", ".cpp")):
                    continue
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, source_dir).replace(os.sep, "/")
                module = module_of(rel)
                if module is None:
                    violations.append(f"{rel}:1: not inside a known module")
                    continue
                public = rel.startswith("include/")
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        quoted = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                        angled = re.match(r"\s*#\s*include\s+<([^>]+)>", line)
                        if quoted:
                            target = quoted.group(1)
                            if not target.startswith("softgrasp/"):
                                if public:
                                    violations.append(f"{rel}:{number}: a public header includes "
                                                      f"\"{target}\" (not under softgrasp/)")
                                continue
                            other = module_of("include/" + target)
                            if other is None:
                                violations.append(f"{rel}:{number}: includes \"{target}\", "
                                                  "which is in no module")
                            elif other != module and other not in ALLOWED[module]:
                                violations.append(f"{rel}:{number}: module {module} may not "
                                                  f"include {other} ({target})")
                        elif angled and public:
                            target = angled.group(1)
                            extra = PUBLIC_EXTRA.get(module)
                            if not (STD_HEADER.match(target) or PUBLIC_THIRD_PARTY.match(target)
                                    or (extra and extra.match(target))):
                                violations.append(f"{rel}:{number}: public header of {module} "
                                                  f"includes <{target}> (only the standard "
                                                  "library and Eigen)")
    for v in violations:
        print(v)
    print(f"check_layers: {len(violations)} violations")
    return 1 if violations else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: check_layers.py SOURCE_DIR", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
