#!/usr/bin/env bash
# The AppStream metadata validates (no network: URLs are not fetched) and its newest release is
# the project's version, so a release never ships with the previous one's metadata.
set -euo pipefail
appstreamcli=$1 file=$2 version=$3
"$appstreamcli" validate --no-net --explain "$file"
newest=$(grep -o '<release version="[^"]*"' "$file" | head -1 | sed 's/.*version="\([^"]*\)"/\1/')
if [ "$newest" != "$version" ]; then
  echo "appstream_test: newest <release> in $file is \"$newest\", the project's version is $version: add a <release> entry" >&2
  exit 1
fi
echo "appstream_test: newest release $newest = project version"
