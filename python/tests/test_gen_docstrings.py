"""python/tools/gen_docstrings.py on its own: headers of the same file name in different folders
(e.g. contact/contact.hpp and fem/contact/contact.hpp) get distinct namespaces, unique names keep
their stem, and the output is valid C++."""
import importlib.util
import os
import shutil
import subprocess

import pytest

_TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tools",
                     "gen_docstrings.py")


def _load_tool():
    spec = importlib.util.spec_from_file_location("gen_docstrings", _TOOL)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _header(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return str(path)


def _headers(root):
    a = _header(os.path.join(root, "include", "contact", "contact.hpp"),
                "#pragma once\n/// @file\n/// The rigid contact.\n\n/// Rigid one.\nint rigid();\n")
    b = _header(os.path.join(root, "include", "fem", "contact", "contact.hpp"),
                "#pragma once\n/// @file\n/// The FEM contact.\n\n/// Soft one.\nint soft();\n")
    c = _header(os.path.join(root, "include", "wrench", "unique.hpp"),
                "#pragma once\n/// Only one.\nint only();\n")
    return a, b, c


def test_same_file_names_get_the_sub_path(tmp_path):
    tool = _load_tool()
    a, b, c = _headers(str(tmp_path))
    names = tool.namespace_names([a, b, c])
    assert names == {a: "contact_contact", b: "fem_contact_contact", c: "unique"}
    out = tmp_path / "gen" / "doc.hpp"
    tool.main(["gen_docstrings.py", str(out), b, c, a])
    text = out.read_text(encoding="utf-8")
    assert "namespace contact_contact {" in text
    assert "namespace fem_contact_contact {" in text
    assert "namespace unique {" in text
    # each header's own docs under its own name
    rigid = text.index("namespace contact_contact {")
    soft = text.index("namespace fem_contact_contact {")
    assert 'rigid = R"doc(Rigid one.)doc"' in text[rigid:text.index("}", rigid)]
    assert 'soft = R"doc(Soft one.)doc"' in text[soft:text.index("}", soft)]
    # the order of the arguments does not change the output
    again = tmp_path / "gen" / "again.hpp"
    tool.main(["gen_docstrings.py", str(again), a, c, b])
    assert again.read_text(encoding="utf-8") == text


def test_the_same_header_twice_is_rejected(tmp_path):
    tool = _load_tool()
    a, _, _ = _headers(str(tmp_path))
    with pytest.raises(SystemExit, match="given twice"):
        tool.namespace_names([a, os.path.join(os.path.dirname(a), ".", "contact.hpp")])


@pytest.mark.skipif(shutil.which("c++") is None, reason="no C++ compiler")
def test_the_output_compiles(tmp_path):
    tool = _load_tool()
    a, b, c = _headers(str(tmp_path))
    out = tmp_path / "doc.hpp"
    tool.main(["gen_docstrings.py", str(out), a, b, c])
    use = tmp_path / "use.cpp"
    use.write_text('#include "doc.hpp"\nnamespace d = softgrasp::python::doc;\n'
                   "const char* x[] = {d::contact_contact::rigid, d::fem_contact_contact::soft,"
                   " d::unique::only, d::fem_contact_contact::file_};\n", encoding="utf-8")
    subprocess.run(["c++", "-std=c++20", "-fsyntax-only", str(use)], check=True,
                   cwd=str(tmp_path))
