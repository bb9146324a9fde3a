"""runner/ is one library a folder (runner/CMakeLists.txt). Two rules keep it readable; this
test fails, naming the file and the include, when either is broken.

1. A folder includes headers only of itself and of the runner libraries that its
   target_link_libraries(satsim_runner_<folder> PUBLIC ...) names, so the build file's
   dependencies are the code's. The rule reads them from runner/CMakeLists.txt.
2. Only runner/mode_dispatch.cpp chooses between the two modes: no other file of runner/
   reaches both gridworld and car-following headers, directly or through the headers it
   includes, so a mode's code can be read, changed and tested without the other's.
   config/scenario.h (the variant of both scenario kinds) counts as neither and is not
   followed: it names a mode, it runs none.

usage: python3 layering_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

DISPATCH = "runner/mode_dispatch.cpp"
GRIDWORLD = re.compile(r"^(runner/gridworld/|runner/sweep/gridworld_|sim/gridworld/|config/gridworld_)")
FOLLOWING = re.compile(r"^(runner/following/|runner/sweep/following_|sim/car/|config/following_)")
NEITHER = {"config/scenario.h"}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def declared_dependencies(cmake_text):
    """{folder: {folders it links}} from target_link_libraries(satsim_runner_<x> PUBLIC ...)."""
    deps = {}
    for m in re.finditer(r"target_link_libraries\(satsim_runner_(\w+) PUBLIC([^)]*)\)", cmake_text):
        deps.setdefault(m.group(1), set()).update(re.findall(r"satsim_runner_(\w+)", m.group(2)))
    return deps


def library_of(include):
    """The runner library a runner/ include belongs to (mode_dispatch.h is `dispatch`)."""
    parts = include.split("/")
    if include == "runner/mode_dispatch.h":
        return "dispatch"
    return parts[1] if len(parts) == 3 else None


def main(src):
    src = pathlib.Path(src)
    includes = {}

    def of(path):
        if path not in includes:
            f = src / path
            includes[path] = INCLUDE.findall(f.read_text()) if f.is_file() else []
        return includes[path]

    def reach(path):
        seen, todo = set(), [path]
        while todo:
            for inc in of(todo.pop()):
                if inc not in seen and inc not in NEITHER:
                    seen.add(inc)
                    todo.append(inc)
        return seen

    deps = declared_dependencies((src / "runner/CMakeLists.txt").read_text())
    if not deps:
        print("FAIL: no target_link_libraries(satsim_runner_* PUBLIC ...) in runner/CMakeLists.txt")
        return 1
    failures = []
    files = sorted(p.relative_to(src).as_posix() for p in (src / "runner").rglob("*") if p.suffix in (".h", ".cpp"))
    for path in files:
        parts = path.split("/")
        if len(parts) == 3:
            folder = parts[1]
            allowed = {folder} | deps.get(folder, set())
            for inc in of(path):
                lib = library_of(inc) if inc.startswith("runner/") else None
                if lib is not None and lib not in allowed:
                    failures.append(f"{path} includes {inc}, but satsim_runner_{folder} does not link satsim_runner_{lib}")
        if path == DISPATCH:
            continue
        reached = reach(path)
        grid = sorted(i for i in reached if GRIDWORLD.match(i))
        following = sorted(i for i in reached if FOLLOWING.match(i))
        if grid and following:
            failures.append(f"{path} reaches both modes ({grid[0]}, {following[0]}); let {DISPATCH} choose")
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        print(f"ok: {len(files)} files; every runner/ folder includes only what it links, "
              f"and only {DISPATCH} reaches both modes")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
