"""Writes the type stubs of feature_curves from their template, the
module's table of keywords and the fields of DetectionParameters, so that
every keyword of the C++ table is in them with its type, default and
meaning, and every field with its type and default.

    python3 make_stub.py PACKAGE_PARENT TEMPLATE OUTPUT

PACKAGE_PARENT is the folder holding the built package feature_curves.  In
TEMPLATE, a line ``@keywords NAME@`` becomes the keyword parameters of the
function NAME (indented as the marker), ``@meanings NAME@`` their
meanings, for its docstring, and ``@fields DetectionParameters@`` the
fields of that dataclass.
"""
import re
import sys
import textwrap

MARKER = re.compile(r"^(?P<indent>\s*)@(?P<what>keywords|meanings|fields) (?P<function>\w+)@\s*$")


def expand(template, keywords, fields):
    out = []
    for line in template.splitlines():
        m = MARKER.match(line)
        if not m:
            out.append(line)
            continue
        if m["what"] == "fields":
            for name, kind, default, _ in fields:
                out.append(f"{m['indent']}{name}: {kind} = {default!r}")
            continue
        indent, rows = m["indent"], keywords(m["function"])
        if not rows:
            raise SystemExit(f"make_stub: no keyword of the table is for {m['function']}")
        for name, kind, default, meaning in rows:
            if m["what"] == "keywords":
                out.append(f"{indent}{name}: {kind.__name__} | None = {default!r},")
            else:
                out.append(f"{indent}{name}: {kind.__name__} or None, default {default!r}")
                out.extend(textwrap.wrap(meaning, 76, initial_indent=indent + "    ",
                                         subsequent_indent=indent + "    "))
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 4:
        raise SystemExit(__doc__)
    sys.path.insert(0, argv[1])
    import feature_curves
    with open(argv[2], encoding="utf-8") as f:
        template = f.read()
    stub = expand(template, feature_curves.keywords, feature_curves._core.detection_parameter_fields())
    with open(argv[3], "w", encoding="utf-8") as f:
        f.write(stub)


if __name__ == "__main__":
    main(sys.argv)
