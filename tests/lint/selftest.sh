#!/usr/bin/env bash
# The lint test can fail, on every one of its checks: on a copy of the tree
# (modules/, apps/, docs/architecture.md), one violation of each check at a
# time makes lint.py fail with the check's message, naming the file; the
# copy as it is passes.
#
#   selftest.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work/tree/docs"
cp -r "$src/modules" "$src/apps" "$src/.clang-format" "$work/tree/"
cp "$src/docs/architecture.md" "$work/tree/docs/"
lint() { python3 "$src/tests/lint/lint.py" "$work/tree" > "$work/out.txt" 2>&1; }
lint || { cat "$work/out.txt"; echo "selftest: the copy as it is fails" >&2; exit 1; }

checks=0
# expect WHAT FILE MESSAGE EDIT...: EDIT (a command) changes FILE of the copy;
# lint must then fail with a line that starts with FILE and holds MESSAGE
# (a grep -E pattern); FILE is restored after.
expect() {
  local what=$1 file=$2 message=$3
  shift 3
  cp "$work/tree/$file" "$work/saved"
  "$@" "$work/tree/$file"
  if lint; then echo "selftest: $what passed" >&2; exit 1; fi
  grep -E "^$file(:[0-9]+)*: .*$message" "$work/out.txt" > /dev/null ||
    { cat "$work/out.txt"; echo "selftest: $what is not named ($message)" >&2; exit 1; }
  cp "$work/saved" "$work/tree/$file"
  checks=$((checks + 1))
}
# A line appended, or inserted after line 1.
append() { printf '%s\n' "$1" >> "$2"; }
after_first() { sed -i "1a $1" "$2"; }
before_first() { sed -i "1i $1" "$2"; }
links() { sed -i "s|PUBLIC tfservo::core Eigen3::Eigen|PUBLIC tfservo::core $1 Eigen3::Eigen|" "$2"; }

expect "a link to no module" modules/control/CMakeLists.txt "links tfservo::nothing, which is no module target" \
  links tfservo::nothing
expect "an arrow up" modules/control/CMakeLists.txt "links tfservo::cli, a module after it" links tfservo::cli
expect "a wrong-way include" modules/control/src/features.cpp "#include <tfservo/cli/App.h>: control may include" \
  after_first '#include <tfservo/cli/App.h>'
expect "a test switch in an installed header" modules/core/include/tfservo/core/text.h \
  "an installed header with a test-only switch" append '#ifdef TFSERVO_TESTING
#endif'
expect "TCLAP outside the commands" modules/experiment/src/Plots.cpp "TCLAP belongs to modules/cli/src only" \
  after_first '#include <tclap/CmdLine.h>'
expect "a fork in the campaign module" modules/campaign/src/CampaignReport.cpp \
  "modules/campaign never forks, signals or spawns" after_first '#include <unistd.h>'
for call in 'fork()' '::kill(1, 15)' 'std::raise(2)' 'execvp("gnuplot", nullptr)'; do
  expect "a process call in the campaign module: $call" modules/campaign/src/CampaignReport.cpp \
    "modules/campaign never forks, signals or spawns" append "namespace tfservo { int spawned() { return $call; } }"
done
expect "a library in the controller" modules/control/src/features.cpp \
  "opencv2/core.hpp>: control includes Eigen, the standard library and core only" after_first '#include <opencv2/core.hpp>'
expect "a C header in the controller" modules/control/src/features.cpp \
  "math.h>: control includes Eigen, the standard library and core only" after_first '#include <math.h>'
expect "an own header not first" modules/control/src/marey.cpp 'its own header first' before_first '#include <cmath>'
expect "a module missing from the architecture's table" docs/architecture.md "the module table lists" \
  sed -i '/^| core | `tfservo::core`/d'
for call in 'std::system("gnuplot x")' 'popen("squeue", "r")' 'execl("/bin/sh", "sh", "-c", "sbatch", nullptr)'; do
  expect "a shell line: $call" modules/experiment/src/Plots.cpp "no shell line" \
    append "namespace tfservo { int shell() { return $call; } }"
done
expect "a robot's kind decided by its model outside modules/robot" modules/cli/src/GantryApp.cpp \
  "a robot's kind decided outside modules/robot" \
  append 'namespace tfservo { bool arm(robot::RobotModel m) { return m != robot::RobotModel::Afma6; } }'
expect "a mis-formatted line" modules/control/src/marey.cpp "error: code should be clang-formatted" \
  append 'namespace tfservo { int   misformatted(){return 1;} }'
echo "selftest: lint fails on each of its $checks planted violations, naming the file, and passes without them"
