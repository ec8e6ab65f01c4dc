#!/usr/bin/python3
"""Runs every snippet of README.md and docs/**/*.md, so the docs cannot drift from the code.

usage: check_docs.py VELUM REPO_ROOT WORK_DIR

The convention (docs/development.md, "Tested docs"):

* Every fenced block names its language.
  - ```toml : checked with `velum check`. A block is a whole case unless the line before the
    fence is `<!-- check: base=cases/NAME.toml -->`: the block is then appended to that case's
    text (TOML rules apply: the tables it opens are added, a [[membrane.force]] joins the base's
    last membrane) and the result is checked.
  - ```sh : every command (one line, `\\` continues it, `# ...` is a comment) runs in a fresh
    temporary folder, one per block, in order, where `velum` and `build/velum` are the built
    binary and `cases/`, `scripts/` and `tools/` are the repository's. `velum run` gets
    `--set run.end_time=` a few steps (4 run.dt; 8 run.dt with --restart, so that the
    continuation has steps to run) and, when the shortened run did not write the checkpoint a
    `--restart DIR/checkpoint_N` names, the newest checkpoint in DIR.
  - ```text, cpp, cmake, json, csv, python: shown, not executed (output, messages, code).
* `<!-- check: skip REASON -->` on the line before a fence: not executed; REASON is required and
  printed (for commands that build the project or run for minutes).

Also: docs/case-reference.md must be the output of `velum config-doc`, every cases/*.toml must
pass `velum check` and be listed in the table of cases of docs/user-guide.md, every relative Markdown link must name an existing file, and every dotted
case key in a code span of the prose (`fluid.ibm.mdf_iterations`, `--set run.end_time=2`) whose
first part is a table of the case must be a key or table of the schema.
A failure names the file and line of the snippet.
"""
import glob
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

try:
    import tomllib
except ImportError:  # Python < 3.11
    print("check_docs.py needs Python 3.11 (tomllib); skipped")
    sys.exit(77)

SHOWN = {"text", "cpp", "cmake", "json", "csv", "python"}
COMMAND_LIMIT_S = 30
MARKER = re.compile(r"^\s*<!--\s*check:\s*(.*?)\s*-->\s*$")


class Block:
    def __init__(self, path, line, lang, lines, marker):
        self.path, self.line, self.lang, self.lines, self.marker = path, line, lang, lines, marker

    def where(self, offset=0):
        return f"{self.path}:{self.line + offset}"


def blocks(path, rel):
    """Fenced blocks of a Markdown file; `line` is the fence's line (1-based)."""
    out, lines = [], open(path, encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)(```+|~~~+)(.*)$", lines[i])
        if not m:
            i += 1
            continue
        fence, lang, start = m.group(2), m.group(3).strip(), i
        j = i + 1
        while j < len(lines) and not lines[j].strip().startswith(fence):
            j += 1
        prev = lines[start - 1] if start > 0 else ""
        mk = MARKER.match(prev)
        out.append(Block(rel, start + 1, lang, lines[start + 1 : j], mk.group(1) if mk else None))
        i = j + 1
    return out


def commands(block):
    """(offset from the fence, command text) for each command of a sh block."""
    out, cur, first = [], "", None
    for k, raw in enumerate(block.lines, start=1):
        s = raw.strip()
        if not cur and (not s or s.startswith("#")):
            continue
        if first is None:
            first = k
        if s.endswith("\\"):
            cur += s[:-1] + " "
            continue
        cur += s
        out.append((first, cur))
        cur, first = "", None
    return out


def strip_comment(tokens):
    for i, t in enumerate(tokens):
        if t.startswith("#"):
            return tokens[:i]
    return tokens


class Checker:
    def __init__(self, velum, repo, work):
        self.velum, self.repo, self.work = os.path.abspath(velum), repo, work
        self.failures, self.ran, self.skipped, self.shown = [], 0, [], 0
        self.n_block = 0

    def fail(self, where, what):
        self.failures.append(f"{where}: {what}")

    def velum_out(self, args, cwd, timeout=COMMAND_LIMIT_S):
        env = dict(os.environ, OMP_NUM_THREADS="1", HOME=self.work)
        return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True,
                              timeout=timeout)

    def fresh_dir(self):
        self.n_block += 1
        d = os.path.join(self.work, f"block{self.n_block:03d}")
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(os.path.join(d, "build"))
        os.symlink(self.velum, os.path.join(d, "build", "velum"))
        for sub in ("cases", "scripts", "tools"):
            os.symlink(os.path.join(self.repo, sub), os.path.join(d, sub))
        return d

    # --- toml -------------------------------------------------------------------------------
    def check_toml(self, b):
        d = self.fresh_dir()
        text, base_lines = "\n".join(b.lines) + "\n", 0
        if b.marker:
            m = re.fullmatch(r"base=(\S+)", b.marker)
            if not m:
                return self.fail(b.where(), f"unknown marker '{b.marker}' (base=cases/NAME.toml or skip REASON)")
            base = os.path.join(self.repo, m.group(1))
            if not os.path.isfile(base):
                return self.fail(b.where(), f"base case {m.group(1)} does not exist")
            base_text = open(base, encoding="utf-8").read()
            if not base_text.endswith("\n"):
                base_text += "\n"
            base_lines = base_text.count("\n")
            text = base_text + text
        path = os.path.join(d, "snippet.toml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        r = self.velum_out([self.velum, "check", path], d)
        self.ran += 1
        if r.returncode != 0:
            msg = (r.stdout + r.stderr).strip()

            def doc_line(mm):
                n = int(mm.group(1))
                return f"{b.path}:{b.line + n - base_lines}:" if n > base_lines else f"(base):{n}:"

            msg = re.sub(r"\S*snippet\.toml:(\d+):", doc_line, msg)
            msg = re.sub(r"\S*snippet\.toml", "(snippet)", msg)
            hint = "" if b.marker or "dimension" in text else \
                " (a fragment? put <!-- check: base=cases/NAME.toml --> before the fence)"
            self.fail(b.where(), f"velum check fails{hint}:\n    " + msg.replace("\n", "\n    "))

    # --- sh ---------------------------------------------------------------------------------
    def shorten_run(self, tokens, cwd):
        """A velum run with an end time of a few steps; a --restart of a checkpoint the short run
        did not write takes the newest one in that folder."""
        args, case, sets, restart = tokens[2:], None, [], None
        i = 0
        while i < len(args):
            a = args[i]
            if a in ("-o", "--out", "--threads", "--sweep"):
                i += 2
                continue
            if a == "--set":
                sets.append(args[i + 1])
                i += 2
                continue
            if a == "--restart":
                restart = i + 1
                i += 2
                continue
            if not a.startswith("-") and case is None:
                case = a
            i += 1
        dt = None
        for s in sets:
            if s.startswith("run.dt="):
                dt = float(s.split("=", 1)[1])
        if dt is None and case and os.path.isfile(os.path.join(cwd, case)):
            with open(os.path.join(cwd, case), "rb") as f:
                dt = tomllib.load(f).get("run", {}).get("dt")
        if dt is None:
            return tokens
        steps = 4
        if restart is not None:
            steps = 8
            ck = os.path.join(cwd, args[restart])
            if not os.path.exists(ck):
                found = sorted(glob.glob(os.path.join(os.path.dirname(ck), "checkpoint_*")))
                found = [p for p in found if ".tmp" not in p]
                if found:
                    args[restart] = os.path.relpath(found[-1], cwd)
        return tokens[:2] + args + ["--set", f"run.end_time={steps * dt!r}"]

    def run_sh(self, b):
        d = self.fresh_dir()
        for off, cmd in commands(b):
            where = b.where(off)
            try:
                tokens = strip_comment(shlex.split(cmd, comments=False))
            except ValueError as e:
                self.fail(where, f"cannot parse the command ({e}): {cmd}")
                continue
            if not tokens:
                continue
            is_velum = os.path.basename(tokens[0]) == "velum"
            if is_velum:
                tokens[0] = self.velum
                if len(tokens) > 1 and tokens[1] == "run":
                    tokens = self.shorten_run(tokens, d)
                args = tokens
            else:
                args = ["bash", "-c", cmd]
            env = dict(os.environ, OMP_NUM_THREADS="1", HOME=self.work,
                       PATH=os.path.join(d, "build") + os.pathsep + os.environ.get("PATH", ""))
            t0 = time.monotonic()
            try:
                r = subprocess.run(args, cwd=d, env=env, capture_output=True, text=True,
                                   timeout=COMMAND_LIMIT_S)
            except subprocess.TimeoutExpired:
                self.fail(where, f"`{cmd}` ran past {COMMAND_LIMIT_S} s: give it a cheap form or a "
                                 "<!-- check: skip REASON --> marker")
                continue
            self.ran += 1
            if r.returncode != 0:
                out = (r.stdout + r.stderr).strip().splitlines()[-15:]
                self.fail(where, f"`{cmd}` exits with {r.returncode}:\n    " + "\n    ".join(out))
            elif time.monotonic() - t0 > 5:
                print(f"note: {where}: `{cmd}` took {time.monotonic() - t0:.1f} s")

    # --- the whole tree ---------------------------------------------------------------------
    def check_block(self, b):
        if b.marker and b.marker.startswith("skip"):
            reason = b.marker[4:].strip(" :—-")
            if not reason:
                return self.fail(b.where(), "a skip marker needs its reason: <!-- check: skip REASON -->")
            self.skipped.append(f"{b.where()} ({b.lang}): {reason}")
            return
        if b.lang == "toml":
            self.check_toml(b)
        elif b.lang == "sh":
            if b.marker:
                return self.fail(b.where(), f"unknown marker '{b.marker}' for a sh block (skip REASON)")
            self.run_sh(b)
        elif b.lang in SHOWN:
            self.shown += 1
        else:
            self.fail(b.where(), f"fenced block without a known language ('{b.lang}'): use toml, "
                                 f"sh, or one of {', '.join(sorted(SHOWN))}")

    def check_links(self, path, rel):
        text = open(path, encoding="utf-8").read()
        # Not inside fenced blocks or code spans.
        text = re.sub(r"```.*?```", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
        for n, line in enumerate(text.split("\n"), start=1):
            line = re.sub(r"`[^`]*`", "", line)
            for target in re.findall(r"\]\(([^)\s]+)\)", line):
                if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                    continue
                t = target.split("#", 1)[0]
                full = os.path.normpath(os.path.join(os.path.dirname(path), t))
                if not os.path.exists(full):
                    self.fail(f"{rel}:{n}", f"link to {target}: no such file")
                elif not full.startswith(self.repo + os.sep):
                    self.fail(f"{rel}:{n}", f"link to {target}: outside the repository")

    def schema_paths(self):
        """Dotted paths (tables and keys, array indices dropped) of `velum config-doc`."""
        r = self.velum_out([self.velum, "config-doc"], self.work)
        paths, table = set(), ""
        for line in r.stdout.splitlines():
            h = re.match(r"^#+ `\[*([\w.]+)\]*`", line)
            if h:
                table = h.group(1)
                paths.add(table)
                continue
            if line.startswith("## (top level)"):
                table = ""
                continue
            k = re.match(r"^\| `(\w+)` \|", line)
            if k:
                paths.add(f"{table}.{k.group(1)}" if table else k.group(1))
        return paths

    def check_keys(self, path, rel, paths):
        tables = {p for p in paths if "." not in p}
        text = open(path, encoding="utf-8").read()
        text = re.sub(r"```.*?```", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
        ext = re.compile(r"\.(json|csv|toml|md|vtu|vti|vtk|pvd|hpp|cpp|py|sh|png|txt)$")
        for n, line in enumerate(text.split("\n"), start=1):
            for span in re.findall(r"`([^`]+)`", line):
                key = re.sub(r"^--set\s+", "", span.strip()).split("=", 1)[0].strip()
                key = re.sub(r"\[\d+\]", "", key)
                if not re.fullmatch(r"[a-z_]+(\.[A-Za-z_][\w]*)+", key) or ext.search(key):
                    continue
                if key.split(".")[0] in tables and key not in paths:
                    self.fail(f"{rel}:{n}", f"`{span}`: the case schema has no key {key} "
                                            "(velum config-doc lists them)")

    def check_generated(self):
        r = self.velum_out([self.velum, "config-doc"], self.work)
        ref = os.path.join(self.repo, "docs", "case-reference.md")
        if r.returncode != 0 or not os.path.isfile(ref) or open(ref, encoding="utf-8").read() != r.stdout:
            self.fail("docs/case-reference.md:1", "is not the output of `velum config-doc`: "
                      "regenerate it with build/velum config-doc > docs/case-reference.md")
        guide = open(os.path.join(self.repo, "docs", "user-guide.md"), encoding="utf-8").read()
        for case in sorted(glob.glob(os.path.join(self.repo, "cases", "*.toml"))):
            name = "cases/" + os.path.basename(case)
            if f"| `{name}` |" not in guide:
                self.fail("docs/user-guide.md:1", f"the table of cases does not list {name}")
            r = self.velum_out([self.velum, "check", case], self.work)
            self.ran += 1
            if r.returncode != 0:
                self.fail(os.path.relpath(case, self.repo) + ":1",
                          "velum check fails:\n    " + (r.stdout + r.stderr).strip().replace("\n", "\n    "))


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    velum, repo, work = sys.argv[1], os.path.realpath(sys.argv[2]), os.path.abspath(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    c = Checker(velum, repo, work)
    t0 = time.monotonic()
    files = [os.path.join(repo, "README.md")] + sorted(
        glob.glob(os.path.join(repo, "docs", "**", "*.md"), recursive=True))
    n_blocks, paths = 0, c.schema_paths()
    for path in files:
        rel = os.path.relpath(path, repo)
        c.check_links(path, rel)
        if not rel.startswith("docs/case-reference"):
            c.check_keys(path, rel, paths)
        for b in blocks(path, rel):
            n_blocks += 1
            c.check_block(b)
    c.check_generated()
    print(f"{len(files)} files, {n_blocks} fenced blocks: {c.ran} snippets and commands run, "
          f"{c.shown} blocks shown only (text or code), {len(c.skipped)} skipped; "
          f"{time.monotonic() - t0:.1f} s")
    for s in c.skipped:
        print("skipped: " + s)
    for f in c.failures:
        print("FAIL: " + f)
    if c.failures:
        print(f"{len(c.failures)} problems")
        sys.exit(1)


if __name__ == "__main__":
    main()
