#!/usr/bin/env python3
# Checks that the manual shows what its text says, on the sources and on
# Doxygen's XML output of them (run_doxygen.cmake writes it beside the HTML).
# The test feature_curves_manual_check runs it after feature_curves_doxygen:
#   check_manual.py DOC_DIR XML_DIR CGAL_PARAMETERS_INTERFACE
# (DOC_DIR is doc/Feature_curves; the last argument is CGAL's
# STL_Extension/internal/parameters_interface.h, the list of CGAL's named
# parameters.)  Exits 1, listing every failure, when one of these fails:
#
# Excerpts.  Every \include, \dontinclude with \skip, \skipline, \line and
#   \until, \snippet and \verbinclude of every page and public header is
#   resolved as Doxygen resolves it; each must be non-empty, each \snippet
#   must find its [marker] twice, and each must be among the code listings
#   Doxygen rendered for that page.  An excerpt labelled as the signature of a
#   function F must be F's declaration as the reference documents it
#   (comments aside), with no internal:: name.  It is so labelled when it sits
#   in a section whose title says "Signature" on a page titled "F()" (or a
#   section "Signature of F()"), or when it is the [Signature...] snippet of
#   the header F.h.
# Reference.  No documented declaration names internal:: or enable_if; every
#   named parameter of parameters.h is documented; the group of functions
#   lists them in the order of the classified reference pages
#   (PackageDescription.txt), which name every documented class and function;
#   a declaration written for Doxygen (#ifdef DOXYGEN_RUNNING) has the template
#   and parameters of the one compiled (#else).
# Named parameters.  Every row of every \cgalNamedParamsBegin table of a
#   public header, the Doxyfile's aliases expanded (the rows that several
#   tables share are aliases of named_parameters.doxyfile), has a description,
#   a type and a default; \cgalParamNBegin names one of CGAL's parameters and
#   \fcParamNBegin one of the package's; the type of an output map names its
#   key; a table names no shared row that is not defined.
# Licence.  Every header under include/ starts with the SPDX line, and
#   LICENSE names the licence and where Debian installs its text.
import os
import re
import sys
import xml.etree.ElementTree as ET

failures = []


def fail(where, message):
    failures.append(f"{where}: {message}")


def squeeze(text):
    """Text without any white space: declarations compare whatever their layout."""
    return re.sub(r"\s+", "", text)


# ---------------------------------------------------------------- Doxyfile

def doxyfile_values(path, values=None):
    """The settings of a Doxyfile, with the files it @INCLUDEs (relative to its folder)."""
    values = {} if values is None else values
    text = open(path, encoding="utf-8").read().replace("\\\n", " ")
    for line in text.splitlines():
        include = re.match(r"^\s*@INCLUDE\s*=\s*(\S+)\s*$", line)
        if include:
            doxyfile_values(os.path.join(os.path.dirname(path), include.group(1)), values)
            continue
        m = re.match(r"^\s*([A-Z_]+)\s*(\+?=)\s*(.*)$", line)
        if not m:
            continue
        items = re.findall(r'"(?:[^"\\]|\\.)*"|\S+', m.group(3))
        items = [i[1:-1] if i.startswith('"') else i for i in items]
        if m.group(2) == "+=":
            values.setdefault(m.group(1), []).extend(items)
        else:
            values[m.group(1)] = items
    return values


# ---------------------------------------------------------------- excerpts

class Example_files:
    """Doxygen's EXAMPLE_PATH: a file is found by its name or its path below an entry."""

    def __init__(self, doc_dir, entries):
        self.doc_dir = doc_dir
        self.entries = [os.path.normpath(os.path.join(doc_dir, e)) for e in entries]

    def find(self, name):
        for e in self.entries:
            if os.path.isfile(e) and (os.path.basename(e) == name or e.endswith("/" + name)):
                return e
            candidate = os.path.join(e, name)
            if os.path.isdir(e) and os.path.isfile(candidate):
                return candidate
        return None


class Excerpt:
    def __init__(self, page, line, command, file, text, section, is_doc=False):
        self.page, self.line, self.command, self.file = page, line, command, file
        self.text, self.section, self.is_doc = text, section, is_doc
        self.signature_of = None

    def where(self):
        return f"{os.path.relpath(self.page)}:{self.line}"


COMMAND = re.compile(r"\\(include|includelineno|dontinclude|skip|skipline|line|until|snippet|snippetlineno|"
                     r"snippetdoc|verbinclude)(\{[^}]*\})?[ \t]+(.*)$")


def doc_lines(path):
    """The lines of a page, or of a header's doc comments, with their numbers."""
    lines = open(path, encoding="utf-8").read().split("\n")
    if not path.endswith(".h"):
        return list(enumerate(lines, 1))
    result, inside = [], False
    for number, line in enumerate(lines, 1):
        stripped = line.strip()
        if not inside and stripped.startswith("/*!"):
            inside = True
        if inside or stripped.startswith("///") or stripped.startswith("//!"):
            result.append((number, re.sub(r"^\s*(/\*!|\*/|///?|//!|\*)?", "", line)))
        if inside and "*/" in stripped:
            inside = False
    return result


def snippet_lines(path, marker, where):
    lines = open(path, encoding="utf-8").read().split("\n")
    tag = f"[{marker}]"
    hits = [i for i, l in enumerate(lines) if tag in l]
    if len(hits) < 2:
        fail(where, f"\\snippet {os.path.basename(path)} {marker}: the marker {tag} appears "
                    f"{len(hits)} time(s) in {path}, not twice")
        return []
    return lines[hits[0] + 1:hits[1]]


def resolve_page(page, files):
    """Every excerpt of a page, as Doxygen would show it."""
    excerpts = []
    section, current, position = "", None, 0
    for number, line in doc_lines(page):
        heading = re.match(r"^\s*#+\s+(.*?)\s*(\{#[^}]*\})?\s*$", line)
        if heading and not page.endswith(".h"):
            section = heading.group(1)
        for m in COMMAND.finditer(line.strip()):
            command, options, argument = m.group(1), m.group(2) or "", m.group(3).strip()
            where = f"{os.path.relpath(page)}:{number}"
            if command in ("include", "includelineno", "verbinclude", "dontinclude", "snippet", "snippetlineno",
                           "snippetdoc"):
                name = argument.split()[0]
                path = files.find(name)
                if path is None:
                    fail(where, f"\\{command} {name}: no such file in EXAMPLE_PATH")
                    current = None
                    continue
                lines = open(path, encoding="utf-8").read().split("\n")
                if command == "dontinclude":
                    current, position = lines, 0
                    current_path = path
                elif command.startswith("snippet"):
                    marker = argument[len(name):].strip()
                    text = snippet_lines(path, marker, where)
                    excerpts.append(Excerpt(page, number, f"\\snippet {name} {marker}", path, text, section,
                                            is_doc="doc" in options or command == "snippetdoc"))
                else:
                    current, position, current_path = lines, 0, path
                    excerpts.append(Excerpt(page, number, f"\\{command} {name}", path, lines, section))
                continue
            # \skip, \skipline, \line, \until: on the file of the last \dontinclude.
            if current is None:
                fail(where, f"\\{command} without a file (\\dontinclude) before it")
                continue
            pattern = argument
            if command == "skip" or command == "skipline":
                found = next((i for i in range(position, len(current)) if pattern in current[i]), None)
                if found is None:
                    fail(where, f"\\{command} {pattern}: not found in {current_path} after line {position}")
                    excerpts.append(Excerpt(page, number, f"\\{command} {pattern}", current_path, [], section))
                    position = len(current)
                    continue
                position = found
                if command == "skipline":
                    excerpts.append(Excerpt(page, number, f"\\skipline {pattern}", current_path,
                                            [current[found]], section))
                    position = found + 1
            elif command == "line":
                found = next((i for i in range(position, len(current)) if current[i].strip()), None)
                shown = [current[found]] if found is not None and pattern in current[found] else []
                excerpts.append(Excerpt(page, number, f"\\line {pattern}", current_path, shown, section))
                position = len(current) if found is None else found + 1
            elif command == "until":
                found = next((i for i in range(position, len(current)) if pattern in current[i]), None)
                end = len(current) if found is None else found + 1
                excerpts.append(Excerpt(page, number, f"\\skip ... \\until {pattern}", current_path,
                                        current[position:end], section))
                position = end
    return excerpts


def without_doc_comments(lines):
    """What Doxygen shows of code (STRIP_CODE_COMMENTS, its default): the code
    without its special comments (/*! */, /** */, ///, //!)."""
    text = re.sub(r"/\*[!*].*?\*/", "", "\n".join(lines), flags=re.S)
    return [l for l in text.split("\n") if not re.match(r"^\s*//[/!]", l)]


def listing_text(element):
    """A <programlisting> of Doxygen's XML as plain text, one line per <codeline>."""
    lines = []
    for codeline in element.iter("codeline"):
        parts = []

        def walk(node):
            if node.tag == "sp":
                parts.append(" ")
            elif node.text:
                parts.append(node.text)
            for child in node:
                walk(child)
                if child.tail:
                    parts.append(child.tail)
        for child in codeline:
            walk(child)
            if child.tail:
                parts.append(child.tail)
        lines.append("".join(parts))
    return lines


def xml_pages(xml_dir, include_root):
    """The code listings Doxygen rendered, by the source file of the page or
    header (whose paths Doxygen gives relative to include/)."""
    listings = {}
    for name in os.listdir(xml_dir):
        if not name.endswith(".xml") or name == "index.xml":
            continue
        root = ET.parse(os.path.join(xml_dir, name)).getroot()
        for compound in root.iter("compounddef"):
            shown = [squeeze("\n".join(listing_text(l))) for l in compound.iter("programlisting")]
            if not shown:
                continue
            for location in compound.iter("location"):
                path = os.path.normpath(os.path.join(include_root, location.get("file")))
                listings.setdefault(path, []).extend(shown)
    return listings


# ---------------------------------------------------------------- reference

def memberdefs(xml_dir):
    for name in sorted(os.listdir(xml_dir)):
        if name.endswith(".xml") and name != "index.xml":
            root = ET.parse(os.path.join(xml_dir, name)).getroot()
            for compound in root.iter("compounddef"):
                for member in compound.iter("memberdef"):
                    yield name, compound, member


def text_of(element):
    return "".join(element.itertext()) if element is not None else ""


def declaration_of(member):
    """A function's declaration as the reference documents it, without white space."""
    template = ""
    parameters = member.find("templateparamlist")
    if parameters is not None:
        items = []
        for p in parameters.findall("param"):
            item = text_of(p.find("type")) + " " + text_of(p.find("declname"))
            if p.find("defval") is not None:
                item += "=" + text_of(p.find("defval"))
            items.append(item)
        template = "template<" + ",".join(items) + ">"
    return squeeze(template + text_of(member.find("type")) + member.findtext("name") + text_of(
        member.find("argsstring")))


def check_signatures(excerpts, functions):
    for e in excerpts:
        if e.signature_of is None:
            continue
        code = [l for l in e.text if not l.strip().startswith("//")]
        shown = squeeze("\n".join(code)).rstrip(";{")
        declarations = functions.get(e.signature_of, [])
        if not declarations:
            fail(e.where(), f"{e.command} is the signature of {e.signature_of}(), which the reference does not document")
        elif shown not in declarations:
            fail(e.where(), f"{e.command} is labelled the signature of {e.signature_of}() but does not show "
                            f"exactly its documented declaration; it shows {len(e.text)} lines:\n    " +
                            "\n    ".join(e.text[:4] + (["..."] if len(e.text) > 4 else [])))
        if "internal::" in shown:
            fail(e.where(), f"{e.command}, a signature, shows an internal:: name")


def label_signatures(excerpts, titles):
    for e in excerpts:
        m = re.match(r"^Signature of `?(\w+)\(\)`?", e.section)
        if m:
            e.signature_of = m.group(1)
        elif "Signature" in e.section:
            m = re.match(r"^`?(\w+)\(\)`?$", titles.get(e.page, ""))
            if m:
                e.signature_of = m.group(1)
        m = re.match(r"^\\snippet (\w+)\.h Signature", e.command)
        if m:
            e.signature_of = m.group(1)


def doxygen_branches(path):
    """(documented, compiled) texts of each #ifdef DOXYGEN_RUNNING ... #else ... #endif of a header."""
    text = open(path, encoding="utf-8").read()
    for m in re.finditer(r"^#ifdef DOXYGEN_RUNNING\n(.*?)^#else\n(.*?)^#endif", text, re.S | re.M):
        yield m.group(1), m.group(2)


def strip_comments(text):
    return re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)


def check_doxygen_declarations(header):
    for documented, compiled in doxygen_branches(header):
        documented = strip_comments(documented).strip()
        if "(" not in documented:
            continue  # a return type alone
        compiled = strip_comments(compiled).split("{", 1)[0]

        def parts(declaration):
            declaration = squeeze(declaration).rstrip(";")
            m = re.match(r"^(template<.*?>)(?=[A-Za-z_:]).*?(\w+\(.*\))$", declaration)
            return (m.group(1), m.group(2)) if m else (declaration, "")
        if parts(documented) != parts(compiled):
            fail(os.path.relpath(header), "the declaration written for Doxygen (#ifdef DOXYGEN_RUNNING) differs "
                                          "from the compiled one in more than its return type")


# ---------------------------------------------------------------- named parameters

def row_aliases(values):
    """The Doxyfile's aliases that stand for rows of a named-parameter table
    (without arguments, replaced by rows or by other such aliases), by name:
    name -> replacement.  The commands that draw a table are left alone."""
    aliases = {}
    for item in values.get("ALIASES", []):
        m = re.match(r"^(\w+)=(.*)$", item, re.S)
        if m and ("ParamNBegin{" in m.group(2) or "\\fcNamedParam" in m.group(2)):
            aliases[m.group(1)] = m.group(2)
    return aliases


def expand_aliases(text, aliases):
    """`text` with every \\name of `aliases` replaced, as Doxygen does, nested
    ones included (the replacements hold no line break, so lines keep their
    numbers)."""
    command = re.compile(r"\\(\w+)(?![\w{])")
    for _ in range(10):
        expanded = command.sub(lambda m: aliases.get(m.group(1), m.group(0)), text)
        if expanded == text:
            break
        text = expanded
    return text


def check_named_parameter_tables(header, cgal_parameters, own_parameters, aliases):
    text = expand_aliases(open(header, encoding="utf-8").read(), aliases)
    where = os.path.relpath(header)
    for table in re.finditer(r"\\cgalNamedParamsBegin(.*?)\\cgalNamedParamsEnd", text, re.S):
        line = text.count("\n", 0, table.start()) + 1
        rows = re.findall(r"\\(cgalParamNBegin|fcParamNBegin)\{(\w+)\}(.*?)\\cgalParamNEnd", table.group(1), re.S)
        if not rows:
            fail(f"{where}:{line}", "a named-parameter table without rows")
        for unknown in re.findall(r"\\(fcNamedParams?\w*)", table.group(1)):
            fail(f"{where}:{line}", f"\\{unknown}: no such shared row in named_parameters.doxyfile")
        for kind, name, body in rows:
            for field in ("cgalParamDescription", "cgalParamType", "cgalParamDefault"):
                if len(re.findall(r"\\" + field + r"\{", body)) != 1:
                    fail(f"{where}:{line}", f"named parameter {name}: needs one \\{field}{{}}")
            if kind == "cgalParamNBegin" and name not in cgal_parameters:
                fail(f"{where}:{line}", f"\\cgalParamNBegin{{{name}}}: not one of CGAL's named parameters "
                                        f"(the package's are written \\fcParamNBegin)")
            if kind == "fcParamNBegin" and name not in own_parameters:
                fail(f"{where}:{line}", f"\\fcParamNBegin{{{name}}}: not a named parameter of parameters.h")
            if kind == "fcParamNBegin" and name.endswith("_map"):
                kind_of = re.search(r"\\cgalParamType\{(.*?)\}\s*\\cgalParam", body, re.S)
                if not kind_of or "key" not in kind_of.group(1):
                    fail(f"{where}:{line}", f"output map {name}: its type must say what its key is")


# ---------------------------------------------------------------- main

def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__ if __doc__ else "usage: check_manual.py DOC_DIR XML_DIR CGAL_PARAMETERS_INTERFACE")
    doc_dir, xml_dir, interface = (os.path.abspath(a) for a in sys.argv[1:])
    root_dir = os.path.normpath(os.path.join(doc_dir, "..", ".."))
    include_dir = os.path.join(root_dir, "include", "CGAL", "Feature_curves")
    values = doxyfile_values(os.path.join(doc_dir, "Doxyfile"))
    files = Example_files(doc_dir, values.get("EXAMPLE_PATH", []))

    # The pages and the public headers, as Doxygen reads them.
    sources = []
    for entry in values.get("INPUT", []):
        path = os.path.normpath(os.path.join(doc_dir, entry))
        if os.path.isdir(path):
            for base, dirs, names in os.walk(path):
                dirs[:] = [d for d in dirs if d != "internal"]
                sources += [os.path.join(base, n) for n in sorted(names) if n.endswith((".h", ".md", ".txt"))]
        else:
            sources.append(path)
    sources = list(dict.fromkeys(sources))
    headers = [s for s in sources if s.endswith(".h") and s.startswith(include_dir)]

    titles = {}
    for s in sources:
        if s.endswith(".md"):
            m = re.match(r"^#\s+(.*?)\s*(\{#[^}]*\})?\s*$", open(s, encoding="utf-8").readline())
            titles[s] = m.group(1) if m else ""

    excerpts = []
    for s in sources:
        excerpts += resolve_page(s, files)
    rendered = xml_pages(xml_dir, os.path.join(root_dir, "include"))
    for e in excerpts:
        if not e.is_doc:
            e.text = without_doc_comments(e.text)
        if not any(l.strip() for l in e.text):
            fail(e.where(), f"{e.command} shows nothing")
            continue
        if e.is_doc:
            continue
        if squeeze("\n".join(e.text)) not in rendered.get(os.path.normpath(e.page), []):
            fail(e.where(), f"{e.command}: Doxygen rendered no such listing on this page (this check resolves the "
                            f"command otherwise than Doxygen)")

    # The reference.
    functions, documented = {}, {}
    for name, compound, member in memberdefs(xml_dir):
        if compound.get("kind") not in ("group", "struct", "class") or member.get("prot") != "public":
            continue
        declaration = squeeze(text_of(member.find("templateparamlist")) + text_of(member.find("type")) +
                              text_of(member.find("argsstring")))
        qualified = member.findtext("qualifiedname") or member.findtext("name")
        for bad in ("internal::", "internal_np::", "enable_if"):
            if bad in declaration:
                fail(f"reference of {qualified}", f"its declaration names {bad}: {declaration}")
        if member.get("kind") == "function" and compound.get("kind") == "group":
            functions.setdefault(member.findtext("name"), []).append(declaration_of(member))
            documented.setdefault(compound.findtext("compoundname"), []).append(member.findtext("name"))
    label_signatures(excerpts, titles)
    check_signatures(excerpts, functions)

    parameters_h = os.path.join(include_dir, "parameters.h")
    own_parameters = re.findall(r"^CGAL_FEATURE_CURVES_NAMED_PARAMETER\((\w+)\)", open(parameters_h).read(), re.M)
    for p in own_parameters:
        if p not in documented.get("PkgFeatureCurvesNamedParameters", []):
            fail("reference", f"the named parameter {p} of parameters.h is not documented")

    package = open(os.path.join(doc_dir, "PackageDescription.txt"), encoding="utf-8").read()
    if "\\cgalPkgDescriptionBegin" not in package or "\\cgalClassifedRefPages" not in package:
        fail("PackageDescription.txt", "needs CGAL's package description and classified reference pages")
    section = re.search(r"\\cgalCRPSection\{Functions\}(.*?)(\\cgalCRPSection|\*/)", package, re.S)
    listed = re.findall(r"CGAL::Feature_curves::(\w+)\(\)", section.group(1)) if section else []
    in_group = list(dict.fromkeys(documented.get("PkgFeatureCurvesAlgorithms", [])))
    if in_group != listed:
        fail("reference", f"the group of functions lists {in_group}, the classified reference pages {listed}")
    for name in os.listdir(xml_dir):
        if re.match(r"^(struct|class)CGAL_1_1Feature__curves_1_1", name):
            compound = ET.parse(os.path.join(xml_dir, name)).getroot().find("compounddef")
            qualified = compound.findtext("compoundname")  # with its namespace, IO:: included
            nested = qualified.rsplit("::", 1)[0] not in ("CGAL::Feature_curves", "CGAL::Feature_curves::IO")
            if not nested and qualified not in package:
                fail("PackageDescription.txt", f"the classified reference pages do not name {qualified}")

    for header in headers:
        check_doxygen_declarations(header)

    # Named parameters.
    cgal_parameters = set(re.findall(r"^CGAL_add_named_parameter\w*\(\s*\w+\s*,\s*\w+\s*,\s*(\w+)",
                                     open(interface).read(), re.M))
    if not cgal_parameters:
        fail(interface, "lists no named parameter")
    for header in headers:
        check_named_parameter_tables(header, cgal_parameters, set(own_parameters), row_aliases(values))

    # Licence.
    spdx = "// SPDX-License-Identifier: GPL-3.0-or-later"
    for base, dirs, names in os.walk(os.path.join(root_dir, "include")):
        for n in sorted(names):
            if n.endswith(".h"):
                path = os.path.join(base, n)
                if open(path, encoding="utf-8").readline().rstrip("\n") != spdx:
                    fail(os.path.relpath(path), f"the first line must be '{spdx}'")
    licence = os.path.join(root_dir, "LICENSE")
    text = open(licence, encoding="utf-8").read() if os.path.isfile(licence) else ""
    if "GPL-3.0-or-later" not in text or "/usr/share/common-licenses/GPL-3" not in text:
        fail("LICENSE", "must name GPL-3.0-or-later and /usr/share/common-licenses/GPL-3")

    signatures = sum(e.signature_of is not None for e in excerpts)
    if failures:
        print(f"check_manual: {len(failures)} failure(s):")
        for f in failures:
            print("  " + f)
        sys.exit(1)
    print(f"check_manual: {len(excerpts)} excerpts ({signatures} signatures) of {len(sources)} sources, "
          f"{sum(len(v) for v in functions.values())} documented functions: all as their text says")


if __name__ == "__main__":
    main()
