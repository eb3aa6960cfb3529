# Sourced by the study scripts: the project paths and a scratch folder (removed at exit) that
# holds RunFunctions, so that copies of tutorials run there as in the source tree.
set -eu
project=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
export SPHDEM_PROJECT_DIR=$project
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$project/tutorials/RunFunctions" "$work/"
