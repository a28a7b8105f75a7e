#!/usr/bin/env python3
"""What include paths cannot hold, checked on the source tree ROOT:

- the arrows: a module links only modules before it in TFSERVO_MODULES
  (modules/CMakeLists.txt), and every `#include <tfservo/X/...>` of a
  target's files names a header of that target or of one it links,
  directly or not (its CMakeLists.txt's tfservo:: dependencies);
- control (the controller) includes Eigen, the standard library and core
  only; only the commands' sources (modules/cli/src) include TCLAP;
  modules/campaign never forks, signals or spawns (no <unistd.h>,
  <sys/wait.h>, <csignal>, <signal.h>, <spawn.h>, <sys/prctl.h>, and no
  call of fork, kill, raise, signal, sigaction, posix_spawn, exec* or
  wait*, whatever declares it);
  no installed header is test-only; docs/architecture.md's module table
  lists the modules of TFSERVO_MODULES, in order;
- no shell: nothing in modules/ or apps/ calls std::system or popen or
  starts `sh -c` (`"sh", "-c"`, `/bin/sh -c`): every child process is
  started with an argument vector (experiment::runProgram);
- robots answer questions: outside modules/robot nothing compares a
  robot::RobotModel (`==`, `!=`, `case`); what a caller needs of the robot's
  kind is a question of robot::RobotOptions or robot::Robot;
- the format: a module's X.cpp includes its own header first, in quotes
  (clang-format's main include), and `clang-format --dry-run --Werror`
  passes over every .h and .cpp of modules/, apps/, tests/ and examples/
  (.clang-format at ROOT).

    lint.py ROOT [--clang-format BINARY]

Prints one line per violation, file:line first, and exits 1 if there is one.
"""
import os
import re
import subprocess
import sys

# A shell line, in code (comments left out): std::system or a bare system(),
# popen, or a shell started with -c.
SHELL_CALL = re.compile(
    r'\bstd::system\s*\(|(?<![\w.:>])system\s*\(|\bpopen\s*\(|"(/bin/)?(ba)?sh"\s*,\s*"-c"|\b(ba)?sh -c\b')
FORBIDDEN_IN_CAMPAIGN = {"unistd.h", "sys/wait.h", "csignal", "signal.h", "spawn.h", "sys/prctl.h"}
# A process or signal call, in code: what modules/campaign leaves to the executors.
PROCESS_CALL = re.compile(
    r"(?<![\w.>])(::)?(std::)?(v?fork|kill|raise|signal|sigaction|posix_spawnp?|exec[lv]p?e?|wait(pid)?)\s*\(")
# A robot's kind decided by its model: compared, or a case of a switch on it.
ROBOT_MODEL_TEST = re.compile(
    r"[!=]=\s*(robot::)?RobotModel::|\bRobotModel::\w+\s*[!=]=|\bcase\s+(robot::)?RobotModel::")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def cmake_words(text, command):
    """The argument words of every `command(...)` call in a CMake file."""
    text = re.sub(r"#[^\n]*", "", text)
    calls = []
    for m in re.finditer(r"\b" + command + r"\s*\(([^)]*)\)", text):
        calls.append(m.group(1).split())
    return calls


def load_modules(root):
    top = open(os.path.join(root, "modules", "CMakeLists.txt")).read()
    m = re.search(r"set\(TFSERVO_MODULES ([^)]*)\)", top)
    if not m:
        sys.exit("lint: no set(TFSERVO_MODULES ...) in modules/CMakeLists.txt")
    order = m.group(1).split()
    targets = {}  # target -> {folder, deps, sources}
    for folder in order:
        path = os.path.join(root, "modules", folder, "CMakeLists.txt")
        if not os.path.exists(path):
            continue
        text = open(path).read()
        for words in cmake_words(text, "tfservo_add_module"):
            name, section, t = words[0], None, {"folder": folder, "deps": set(), "sources": set()}
            for w in words[1:]:
                if w in ("SOURCES", "PUBLIC", "PRIVATE"):
                    section = w
                elif section == "SOURCES":
                    t["sources"].add(os.path.normpath(os.path.join("modules", folder, w)))
                elif w.startswith("tfservo::"):
                    t["deps"].add(w[len("tfservo::"):])
            targets[name] = t
        if folder == "core":
            targets["core"] = {"folder": "core", "deps": set(), "sources": set()}
    return order, targets


def closure(targets, name, seen=None):
    seen = set() if seen is None else seen
    for d in targets.get(name, {}).get("deps", ()):
        if d not in seen:
            seen.add(d)
            closure(targets, d, seen)
    return seen


def owner(targets, folder, rel):
    """The target a file of module `folder` belongs to: the one whose
    sources hold it (a header: its .cpp), else the folder's own target."""
    stem = os.path.splitext(os.path.basename(rel))[0]
    for name, t in targets.items():
        if t["folder"] != folder:
            continue
        if rel in t["sources"] or any(os.path.splitext(os.path.basename(s))[0] == stem for s in t["sources"]):
            return name
    return folder


def header_owner(root, targets, include):
    parts = include.split("/")
    if len(parts) < 3 or parts[0] != "tfservo":
        return None
    folder = parts[1]
    rel = os.path.join("modules", folder, "include", *parts)
    if not os.path.exists(os.path.join(root, rel)):
        return folder  # generated (core/version.h) or missing: the folder's target
    return owner(targets, folder, rel)


def source_files(root, top):
    for base, _, files in os.walk(os.path.join(root, top)):
        for f in sorted(files):
            if f.endswith((".h", ".cpp")):
                yield os.path.relpath(os.path.join(base, f), root)


def check_arrows(root, problems):
    order, targets = load_modules(root)
    rank = {f: i for i, f in enumerate(order)}
    for name, t in targets.items():
        for d in t["deps"]:
            if d not in targets:
                problems.append(f"modules/{t['folder']}/CMakeLists.txt: {name} links tfservo::{d}, which is no module target")
            elif rank[targets[d]["folder"]] > rank[t["folder"]]:
                problems.append(
                    f"modules/{t['folder']}/CMakeLists.txt: {name} links tfservo::{d}, a module after it in TFSERVO_MODULES (an arrow up)")
    for folder in order:
        for rel in source_files(root, os.path.join("modules", folder)):
            me = owner(targets, folder, rel)
            allowed = closure(targets, me) | {me}
            installed = "/include/" in rel
            for n, line in enumerate(open(os.path.join(root, rel), errors="replace"), 1):
                if installed and re.search(r"TFSERVO_TEST|TestHooks", line):
                    problems.append(f"{rel}:{n}: an installed header with a test-only switch")
                call = PROCESS_CALL.search(re.sub(r"^\s*///?.*|\s//\s.*$", "", line)) if folder == "campaign" else None
                if call:
                    problems.append(f"{rel}:{n}: {call.group(0).strip()}: modules/campaign never forks, signals or spawns")
                m = INCLUDE.match(line)
                if not m:
                    continue
                inc = m.group(1)
                where = f"{rel}:{n}: #include <{inc}>"
                other = header_owner(root, targets, inc)
                if other is not None and other not in allowed:
                    problems.append(f"{where}: {me} may include {' '.join(sorted(allowed))} only (the arrows)")
                if "tclap" in inc.lower() and not rel.startswith("modules/cli/src/"):
                    problems.append(f"{where}: TCLAP belongs to modules/cli/src only")
                if folder == "campaign" and inc in FORBIDDEN_IN_CAMPAIGN:
                    problems.append(f"{where}: modules/campaign never forks, signals or spawns")
                if me == "control" and other is None and "/" in inc and not inc.startswith("Eigen/"):
                    problems.append(f"{where}: control includes Eigen, the standard library and core only")
                if me == "control" and other is None and inc.endswith(".h") and "/" not in inc:
                    problems.append(f"{where}: control includes Eigen, the standard library and core only")


def check_own_header(root, problems):
    """A module's X.cpp includes its own header first, in quotes, so that
    clang-format knows it for the main include and keeps it first."""
    modules = os.path.join(root, "modules")
    for folder in sorted(os.listdir(modules)):
        src = os.path.join(modules, folder, "src")
        if not os.path.isdir(src):
            continue
        for f in sorted(os.listdir(src)):
            stem, ext = os.path.splitext(f)
            header = f"tfservo/{folder}/{stem}.h"
            if ext != ".cpp" or not os.path.exists(os.path.join(modules, folder, "include", header)):
                continue
            includes = [m.group(0).strip() for m in map(INCLUDE.match, open(os.path.join(src, f))) if m]
            if not includes or includes[0] != f'#include "{header}"':
                problems.append(f'modules/{folder}/src/{f}:1: its own header first, as #include "{header}"')


def check_architecture_doc(root, problems):
    """docs/architecture.md's module table lists TFSERVO_MODULES in order."""
    doc = os.path.join(root, "docs", "architecture.md")
    if not os.path.exists(doc):
        return
    order, _ = load_modules(root)
    text = open(doc).read()
    table = text[text.index("| module | target |"):] if "| module | target |" in text else ""
    listed = []
    for line in table.splitlines()[2:]:
        if not line.startswith("|"):
            break
        name = line.strip("|").split("|")[0].strip()
        if not listed or listed[-1] != name:
            listed.append(name)
    if listed != order:
        problems.append(f"docs/architecture.md: the module table lists {' '.join(listed)}; "
                        f"modules/CMakeLists.txt has {' '.join(order)}")


def check_no_shell(root, problems):
    """No child process of the libraries and commands is a shell line."""
    for top in ("modules", "apps"):
        for rel in source_files(root, top):
            for n, line in enumerate(open(os.path.join(root, rel), errors="replace"), 1):
                code = re.sub(r"^\s*///?.*|\s//\s.*$", "", line)
                m = SHELL_CALL.search(code)
                if m:
                    problems.append(f"{rel}:{n}: {m.group(0).strip()}: no shell line, run the program with an argument "
                                    "vector (experiment::runProgram)")


def check_robot_kinds(root, problems):
    """Only modules/robot tells one robot model from another."""
    for top in ("modules", "apps", "examples", "tests"):
        for rel in source_files(root, top):
            if rel.startswith("modules/robot/"):
                continue
            for n, line in enumerate(open(os.path.join(root, rel), errors="replace"), 1):
                code = re.sub(r"^\s*///?.*|\s//\s.*$", "", line)
                if ROBOT_MODEL_TEST.search(code):
                    problems.append(f"{rel}:{n}: a robot's kind decided outside modules/robot: ask "
                                    "robot::RobotOptions or robot::Robot a question instead")


def check_format(root, clang_format, problems):
    files = []
    for top in ("modules", "apps", "tests", "examples"):
        if os.path.isdir(os.path.join(root, top)):
            files += [f for f in source_files(root, top) if "/lint/fixtures/" not in f]
    r = subprocess.run([clang_format, "--dry-run", "--Werror", *files], cwd=root, capture_output=True, text=True)
    for line in r.stderr.splitlines():
        if ": error:" in line:
            problems.append(line.split(" [-W")[0] + " (clang-format -i fixes it)")
    if r.returncode != 0 and not any(": error:" in l for l in r.stderr.splitlines()):
        problems.append("clang-format failed: " + r.stderr.strip()[:300])


def main():
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    root = os.path.abspath(args[0])
    clang_format = args[args.index("--clang-format") + 1] if "--clang-format" in args else "clang-format"
    problems = []
    check_arrows(root, problems)
    check_own_header(root, problems)
    check_architecture_doc(root, problems)
    check_no_shell(root, problems)
    check_robot_kinds(root, problems)
    check_format(root, clang_format, problems)
    for p in problems:
        print(p)
    if problems:
        print(f"lint: {len(problems)} problems")
        return 1
    _, targets = load_modules(root)
    print(f"lint: {len(targets)} module targets, their includes along the arrows; no shell line; "
          "no robot kind decided outside modules/robot; the format holds")
    return 0


if __name__ == "__main__":
    sys.exit(main())
