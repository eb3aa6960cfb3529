#!/bin/bash
# testCopiedTutorial.sh <project dir>: a tutorial copied out of the tree, as a user copies one to
# make their own case. Without etc/bashrc its Allrun and Allclean stop with a message and exit
# non-zero, and Allclean deletes nothing; with it, a step that fails (a bad dictionary entry, a
# post-processing script that fails) makes Allrun exit non-zero. The copy that runs to the end
# is tutorial_damBreak (tests/runCase.sh).
project=$1
. "$(dirname "$0")/../common/ShellTestFunctions"

cp -r "$project/tutorials/damBreak" "$work/myCase"
mkdir -p "$work/myCase/0/water"   # stands for a time directory the user made
cd "$work/myCase" || exit 1

# 1. No environment: both scripts refuse, saying what to do.
out=$(env -u SPHDEM_PROJECT_DIR ./Allrun 2>&1) && fail "Allrun without etc/bashrc exited 0"
grep -q "source etc/bashrc" <<< "$out" || fail "Allrun without etc/bashrc did not say to source it: $out"
env -u SPHDEM_PROJECT_DIR ./Allclean > /dev/null 2>&1 && fail "Allclean without etc/bashrc exited 0"
[ -d 0/water ] || fail "Allclean without etc/bashrc deleted 0/"

# 2. With the environment: a step that fails stops Allrun with a non-zero status.
. "$project/etc/bashrc"
./Allclean > /dev/null || fail "Allclean with etc/bashrc failed"
[ -d 0 ] && fail "Allclean with etc/bashrc left 0/"
sphdemDictionary system/createParticlesDict -entry spacing -set notANumber > /dev/null
./Allrun > log.Allrun 2>&1 && fail "Allrun exited 0 although createParticles failed"
grep -q "createParticles failed" log.Allrun || fail "Allrun did not say which step failed: $(cat log.Allrun)"
[ -f log.isphDem ] && fail "Allrun went on to isphDem after createParticles failed"

# 3. A post-processing script that fails (runPython: its status, not tee's).
echo 'raise SystemExit("no data")' > failing.py
(. "$SPHDEM_PROJECT_DIR/tutorials/RunFunctions" && runPython failing.py) > /dev/null 2>&1 \
    && fail "runPython of a failing script exited 0"
grep -q "no data" log.failing || fail "runPython did not log the script's output in log.failing"
echo "a copied tutorial: refuses without etc/bashrc, stops on a failed step with it"
