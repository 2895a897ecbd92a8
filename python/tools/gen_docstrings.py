#!/usr/bin/env python3
"""Generates the Python docstrings from the `///` comments of the C++ headers (written once).

Usage: gen_docstrings.py OUTPUT.hpp HEADER...

For every header `<stem>.hpp` it writes a namespace `softgrasp::python::doc::<stem>` of string
constants, one per documented declaration:

    /// Text above a declaration.          ->  <Scope>_<name>    (Scope = enclosing class/enum)
    double field = 0.0;  ///< trailing     ->  <Struct>_field
    Name(args);  (a constructor)           ->  <Name>_init
    overloads in one header                ->  <name>, <name>_2, <name>_3 ...
    /// @file text                         ->  file_

Headers of the same file name (`contact/contact.hpp`, `fem/contact/contact.hpp`) get their
namespace from the path below the folder the colliding headers share: `contact_contact` and
`fem_contact_contact`. A unique file name keeps its stem; binding a second `foo.hpp` renames
`doc::foo`, and the bindings that name it fail to compile until they use the new name.

A binding that names a constant the headers no longer document fails to compile, so the Python
documentation cannot silently drift from the C++ one. Standard library only.
"""
import os
import re
import sys

_DECL_END = re.compile(r"(\w+)\s*(?:=|;|,|\{|\(|$)")


def _strip_templates(text):
    """Removes balanced <...> groups (template arguments)."""
    out, depth = [], 0
    for ch in text:
        if ch == "<":
            depth += 1
        elif ch == ">" and depth > 0:
            depth -= 1
        elif depth == 0:
            out.append(ch)
    return "".join(out)


def _split_comment(line):
    """(code, doc, kind): kind is 'block' for `///`, 'trailing' for `///<`, None otherwise."""
    idx = line.find("///")
    if idx < 0:
        code = line.split("//", 1)[0]
        return code, None, None
    code, rest = line[:idx], line[idx + 3:]
    if rest.startswith("<"):
        return code, rest[1:].strip(), "trailing"
    return code, rest[1:] if rest.startswith(" ") else rest, "block"


def _clean(lines):
    text = "\n".join(l.rstrip() for l in lines).strip("\n")
    text = re.sub(r"@throws\s+InvalidInput", "Raises InvalidInput (a ValueError)", text)
    text = re.sub(r"@throws\b", "Raises", text)
    text = re.sub(r"@param\s+(\w+)", r"\1:", text)
    return text


def _declared_name(code, scope):
    """The name a declaration introduces, or None (operators, destructors, ...)."""
    text = code.strip()
    for prefix in ("static ", "inline ", "constexpr ", "explicit ", "virtual ", "extern ",
                   "[[nodiscard]] ", "friend "):
        while text.startswith(prefix):
            text = text[len(prefix):].lstrip()
    if not text or text.startswith("~") or "operator" in text or text.startswith("#"):
        return None
    m = re.match(r"(?:class|struct)\s+(\w+)", text)
    if m:
        return m.group(1)
    m = re.match(r"enum\s+(?:class\s+)?(\w+)", text)
    if m:
        return m.group(1)
    m = re.match(r"using\s+(\w+)\s*=", text)
    if m:
        return m.group(1)
    m = _DECL_END.search(_strip_templates(text))
    if not m:
        return None
    name = m.group(1)
    if scope and name == scope[-1]:
        return "init"
    return name


def parse_header(path):
    """[(key, text)] in declaration order, plus the file doc."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    entries = []
    seen = {}
    scope = []        # [(name, depth inside it)]
    pending = None    # class/enum name waiting for its '{'
    depth = 0
    block = []        # pending `///` lines
    in_file_doc = False
    file_doc = []
    last_trailing = None
    decl = None       # accumulated declaration code after a block comment

    def add(name, text):
        base = "_".join([s for s, _ in scope] + [name])
        count = seen.get(base, 0) + 1
        seen[base] = count
        key = base if count == 1 else f"{base}_{count}"
        entries.append([key, text])
        return len(entries) - 1

    i = 0
    while i < len(lines):
        code, doc, kind = _split_comment(lines[i])
        i += 1
        if kind == "block" and not code.strip():
            if doc.strip().startswith("@file"):
                in_file_doc = True
                continue
            if in_file_doc:
                file_doc.append(doc)
                continue
            block.append(doc)
            last_trailing = None
            continue
        in_file_doc = False
        if kind == "trailing" and not code.strip():
            if last_trailing is not None:  # continuation of the previous `///<`
                entries[last_trailing][1] += "\n" + doc
            continue
        last_trailing = None
        stripped = code.strip()
        if stripped.startswith("template") and block and not stripped.endswith(";"):
            continue  # `template <int D>` line between the comment and the declaration
        if block or kind == "trailing":
            # A declaration may span lines: read on until it shows its name.
            text = code
            j = i
            while block and not re.search(r"[(;{=]", text) and j < len(lines) and j < i + 3:
                more, _, _ = _split_comment(lines[j])
                text += " " + more
                j += 1
            name = _declared_name(text, [s for s, _ in scope])
            if name and stripped:
                body = _clean(block) if block else ""
                if kind == "trailing":
                    body = (body + "\n" if body else "") + doc
                idx = add(name, body)
                if kind == "trailing":
                    last_trailing = idx
            block = []
        elif not stripped:
            block = []
        # Scopes: class/struct/enum bodies.
        m = re.match(r"\s*(?:class|struct|enum\s+class|enum)\s+(\w+)", code)
        if m and not re.match(r"\s*(?:class|struct)\s+\w+\s*;", code):
            pending = m.group(1)
        for ch in code:
            if ch == "{":
                depth += 1
                if pending:
                    scope.append((pending, depth))
                    pending = None
            elif ch == "}":
                if scope and scope[-1][1] == depth:
                    scope.pop()
                depth -= 1
            elif ch == ";" and pending and depth >= 0:
                pending = None  # forward declaration
    return entries, _clean(file_doc)


def _identifier(text):
    return re.sub(r"\W", "_", text)


def namespace_names(headers):
    """{path: namespace name}: the stem, or for a stem that several headers share, their paths
    below the folder those headers have in common, joined by '_' (a/x/foo.hpp, b/y/foo.hpp ->
    a_x_foo, b_y_foo). Raises SystemExit if two names still coincide."""
    by_stem = {}
    for path in headers:
        stem = os.path.splitext(os.path.basename(path))[0]
        by_stem.setdefault(stem, []).append(path)
    names = {}
    for stem, paths in by_stem.items():
        if len(paths) == 1:
            names[paths[0]] = _identifier(stem)
            continue
        absolute = [os.path.abspath(p) for p in paths]
        if len(set(absolute)) != len(absolute):
            raise SystemExit(f"gen_docstrings: {stem}.hpp given twice")
        common = os.path.commonpath([os.path.dirname(p) for p in absolute])
        for path, full in zip(paths, absolute):
            rel = os.path.splitext(os.path.relpath(full, common))[0]
            names[path] = _identifier("_".join(rel.split(os.sep)))
    seen = {}
    for path, name in names.items():
        if name in seen:
            raise SystemExit(f"gen_docstrings: {seen[name]} and {path} both give namespace {name}")
        seen[name] = path
    return names


def main(argv):
    out = argv[1]
    headers = sorted(argv[2:], key=lambda p: (os.path.basename(p), p))
    names = namespace_names(headers)
    parts = ["// Generated by python/tools/gen_docstrings.py from the C++ headers' `///` comments.",
             "// Do not edit: change the header comment instead.", "#pragma once", "",
             "namespace softgrasp::python::doc {"]
    for path in headers:
        name = names[path]
        entries, file_doc = parse_header(path)
        parts.append(f"namespace {name} {{  // {os.path.relpath(path)}")
        parts.append(f'inline constexpr const char* file_ = R"doc({file_doc})doc";')
        for key, text in entries:
            parts.append(f'inline constexpr const char* {key} = R"doc({text})doc";')
        parts.append(f"}}  // namespace {name}")
    parts += ["}  // namespace softgrasp::python::doc", ""]
    text = "\n".join(parts)
    # Write only on change, so the bindings are not rebuilt for nothing.
    if not os.path.exists(out) or open(out, encoding="utf-8").read() != text:
        os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
        with open(out, "w", encoding="utf-8") as f:
            f.write(text)


if __name__ == "__main__":
    main(sys.argv)
