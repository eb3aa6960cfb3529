# Sourced by the study scripts: the project's environment (etc/bashrc: copies of tutorials find
# RunFunctions through it) and a scratch folder, removed at exit.
set -eu
project=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
. "$project/etc/bashrc"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
