# What every tests/cli script starts with: its arguments (CASE KEYPOSE WORKDIR), a fresh work folder for the
# case as the current directory, and fail(). Sourced, not run.
case_name=$1
keypose=$2
work=$3/$case_name
rm -rf "$work"
mkdir -p "$work"
cd "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }
