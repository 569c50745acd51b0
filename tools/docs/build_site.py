"""The pages of `make docs` around the generated API references (mk/docs.mk).

    python tools/docs/build_site.py --out build/docs --version 0.1.0

Renders the Markdown documents (docs/guide.md, docs/SPEC.md and the surfaces' READMEs) to
HTML with python-markdown, writes examples.html (the example programs of every surface, as
source) and the landing page index.html, which links the API references that mk/docs.mk
put under build/docs (rust/, c/, cpp/, python/) and shows the pictures of build/docs/img/.
Relative links between the rendered documents point at their HTML pages; a relative link
to a file of the repository that the site does not hold becomes the path in code type (the
site is read away from the tree), so that every link left is one the browser test follows.
"""

from __future__ import annotations

import argparse
import glob
import html
import os
import posixpath
import re

import markdown

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Source document -> page (relative to the site), title.
DOCUMENTS = [
    ("docs/guide.md", "guide.html", "Guide: surfaces, API map, using it, errors, numeric policy"),
    ("docs/SPEC.md", "spec.html", "Specification (docs/SPEC.md)"),
    ("rust/README.md", "pages/rust.html", "The Rust crate"),
    ("cpp/README.md", "pages/cpp.html", "The C++ library"),
    ("capi/README.md", "pages/capi.html", "The C ABI and its calling convention"),
    ("python/README.md", "pages/python.html", "The Python package"),
    ("tools/mr-urdf/README.md", "pages/mr-urdf.html", "mr-urdf"),
    ("conformance/README.md", "pages/conformance.html", "Conformance fixtures and runners"),
    ("bench/README.md", "pages/bench.html", "Benchmarks"),
    ("fuzz/README.md", "pages/fuzz.html", "Fuzzing"),
]

# Every example of the crate (rust/examples/*.rs, whatever is added there) and the downstream
# projects.
EXAMPLES = [
    ("Rust", sorted(os.path.relpath(p, ROOT)
                    for p in glob.glob(os.path.join(ROOT, "rust", "examples", "*.rs")))),
    ("C (pkg-config)", ["examples/downstream-c/main.c", "examples/downstream-c/Makefile"]),
    ("C++ (CMake, either backend)", ["examples/downstream-cpp/CMakeLists.txt",
                                     "examples/downstream-cpp/main.cpp"]),
    ("Python", ["python/tests/scripts/ur5_session.py"]),
]

CSS = """
body { font-family: system-ui, sans-serif; max-width: 60rem; margin: 2rem auto; padding: 0 1rem;
       line-height: 1.45; color: #1b1b1b; }
pre { background: #f5f5f5; padding: .7rem; overflow-x: auto; font-size: .85rem; }
code { font-size: .9em; }
table { border-collapse: collapse; margin: 1rem 0; font-size: .9rem; }
th, td { border: 1px solid #ccc; padding: .25rem .5rem; vertical-align: top; }
img { max-width: 100%; border: 1px solid #ddd; }
nav a { margin-right: 1rem; }
.cards { display: grid; grid-template-columns: repeat(auto-fill, minmax(17rem, 1fr)); gap: .8rem; }
.card { border: 1px solid #ddd; border-radius: 6px; padding: .6rem .9rem; }
.card h3 { margin: .2rem 0 .4rem; font-size: 1rem; }
"""


def page(title, body, depth):
    up = "../" * depth
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title><style>{CSS}</style></head><body>\n"
            f"<nav><a href=\"{up}index.html\">modern-robotics docs</a>"
            f"<a href=\"{up}guide.html\">guide</a><a href=\"{up}spec.html\">spec</a>"
            f"<a href=\"{up}examples.html\">examples</a></nav>\n{body}\n</body></html>\n")


def rewrite_links(text, src, dst, pages, out):
    """Relative hrefs/srcs of a page rendered from `src` (repo path) written at `dst`."""
    src_dir = posixpath.dirname(src)
    dst_dir = posixpath.dirname(dst)

    def fix(m):
        attr, target, label_open = m.group(1), m.group(2), m.group(0)
        if re.match(r"^[a-z][a-z0-9+.-]*:|^#|^/", target):
            return label_open
        path, _, frag = target.partition("#")
        repo_path = posixpath.normpath(posixpath.join(src_dir, path))
        if repo_path in pages:
            new = posixpath.relpath(pages[repo_path], dst_dir or ".")
            return f'{attr}="{new}{"#" + frag if frag else ""}"'
        if os.path.exists(os.path.join(out, posixpath.normpath(posixpath.join(dst_dir, path)))):
            return label_open
        return f'data-repo-path="{html.escape(repo_path)}"'

    text = re.sub(r'(href|src)="([^"]*)"', fix, text)
    # An anchor left without href is the repository path in code type.
    return re.sub(r'<a data-repo-path="([^"]*)"[^>]*>(.*?)</a>',
                  lambda m: f'<code title="{m.group(1)} in the repository">{m.group(2)}</code>',
                  text, flags=re.S)


def render_documents(out):
    pages = {src: dst for src, dst, _ in DOCUMENTS if os.path.exists(os.path.join(ROOT, src))}
    rendered = []
    for src, dst, title in DOCUMENTS:
        if src not in pages:
            continue
        with open(os.path.join(ROOT, src), encoding="utf-8") as f:
            text = f.read()
        body = markdown.markdown(text, extensions=["tables", "fenced_code", "toc", "sane_lists"],
                                 output_format="html")
        body = rewrite_links(body, src, dst, pages, out)
        os.makedirs(os.path.dirname(os.path.join(out, dst)) or out, exist_ok=True)
        with open(os.path.join(out, dst), "w", encoding="utf-8") as f:
            f.write(page(title, body, dst.count("/")))
        rendered.append((dst, title, src))
    return rendered


def render_examples(out):
    parts = ["<h1>Examples</h1><p>The example programs of every surface, as they are in the "
             "repository. The downstream C and C++ projects are built outside the tree by "
             "<code>make test</code> against the installed package and against the unpacked "
             "binary tarball of <code>make dist</code>.</p>"]
    for surface, files in EXAMPLES:
        parts.append(f"<h2>{html.escape(surface)}</h2>")
        for rel in files:
            p = os.path.join(ROOT, rel)
            if not os.path.exists(p):
                continue
            with open(p, encoding="utf-8") as f:
                src = f.read()
            parts.append(f"<h3><code>{html.escape(rel)}</code></h3><pre><code>"
                         f"{html.escape(src)}</code></pre>")
    with open(os.path.join(out, "examples.html"), "w", encoding="utf-8") as f:
        f.write(page("Examples", "\n".join(parts), 0))


def card(title, href, text, out):
    if not os.path.exists(os.path.join(out, href)):
        return (f'<div class="card"><h3>{html.escape(title)}</h3><p>{text}</p>'
                f'<p><em>not built</em></p></div>')
    return (f'<div class="card"><h3><a href="{href}">{html.escape(title)}</a></h3>'
            f"<p>{text}</p></div>")


def landing(out, version, rendered):
    refs = [
        ("Rust: modern_robotics", "rust/modern_robotics/index.html",
         "The crate (rustdoc): the 47 functions by chapter, Model, Robot, IkSolver."),
        ("Rust: modern_robotics_capi", "rust/modern_robotics_capi/index.html",
         "The crate behind the C ABI (rustdoc)."),
        ("Rust: mr-urdf", "rust/mr_urdf/index.html", "The URDF command-line tool (rustdoc)."),
        ("C: modern_robotics.h", "c/html/modern__robotics_8h.html",
         "The C ABI header (Doxygen): every <code>mr_</code> function, status and handle."),
        ("C++: namespace mr", "cpp/html/namespacemr.html",
         "The C++ API (Doxygen), one set of headers for both backends "
         "(<code>modern_robotics::cpp</code> and <code>::rust</code>)."),
        ("Python: modern_robotics_rs", "python/modern_robotics_rs.html",
         "The Python package (pdoc, from the installed package and its stubs)."),
    ]
    docs = "".join(f'<li><a href="{dst}">{html.escape(title)}</a> '
                   f"<small>(<code>{html.escape(src)}</code>)</small></li>"
                   for dst, title, src in rendered)
    pictures = [
        ("img/simulate_control.png", "SimulateControl: the computed-torque experiment of the "
         "reference's docstring (wrong model, Kp=20, Ki=10, Kd=18), through modern_robotics_rs"),
        ("img/ur5_trajectory.png", "UR5: JointTrajectory (FK of each row) against "
         "CartesianTrajectory between the same two frames, quintic time scaling"),
        ("img/ik_bench.png", "Robust IK: solve rate and time per query per solver "
         "(<code>make bench-ik</code>)"),
        ("img/compare.svg", "Time per call per backend (<code>make bench</code>)"),
    ]
    figs = "".join(f'<figure><img src="{src}" alt="{html.escape(re.sub("<[^>]+>", "", cap))}">'
                   f"<figcaption>{cap}</figcaption></figure>"
                   for src, cap in pictures if os.path.exists(os.path.join(out, src)))
    if not os.path.exists(os.path.join(out, "img/compare.svg")):
        figs += ("<p>The speed chart of <code>make bench</code> (build/bench/compare.svg) is "
                 "shown here once <code>make bench</code> has run.</p>")
    body = f"""<h1>modern-robotics {html.escape(version)}</h1>
<p>The algorithms of <em>Modern Robotics</em> (Lynch &amp; Park, 2017) as a Rust crate, a C++
library on Armadillo, a C ABI over the Rust crate (with the same C++ API over it) and a Python
package, held to the reference <code>modern_robotics</code> 1.1.1 by shared fixtures.</p>
<h2>API references</h2><div class="cards">{"".join(card(t, h, x, out) for t, h, x in refs)}</div>
<h2>Guides</h2><ul>{docs}<li><a href="examples.html">Examples</a>: the example programs of
every surface</li></ul>
<h2>Pictures</h2>{figs}
"""
    with open(os.path.join(out, "index.html"), "w", encoding="utf-8") as f:
        f.write(page(f"modern-robotics {version}", body, 0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--version", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rendered = render_documents(args.out)
    render_examples(args.out)
    landing(args.out, args.version, rendered)
    print(f"build_site: {args.out}/index.html, {len(rendered)} documents, examples.html")


if __name__ == "__main__":
    main()
