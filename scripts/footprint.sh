#!/usr/bin/env bash
# What each Debian dependency costs a new user, measured exactly: `apt-get -s install --no-install-recommends`
# (the way scripts/install-deps.sh installs) against a dpkg status file holding only a fresh image's packages.
# Prints a Markdown table: per package of scripts/install-deps.sh, the packages and installed MB it adds alone
# and beyond all the others; then the totals of example.sh (core) and test.sh (python + dev) on top.
# Usage: scripts/footprint.sh [FRESH_LIST] [EXTRA_PKG...]
#   FRESH_LIST: the fresh image's packages, lines "apt<TAB>name[:arch]<TAB>version" (default: the workplace's
#   list of this machine kind's image, if present); EXTRA_PKG: more packages to measure alone (e.g. a removed
#   dependency). The status file is built from this machine's /var/lib/dpkg/status (stanzas of the listed
#   packages), so the machine must hold the fresh image's packages, as every machine of the kind does.
set -euo pipefail
cd "$(dirname "$0")/.."
FRESH="${1:-/work/.library/env/packages/installed-cpp.txt}"
shift || true
[[ -r "$FRESH" ]] || { echo "footprint: no fresh-image package list at $FRESH" >&2; exit 2; }
CORE="$(bash scripts/install-deps.sh --print core | tr '\n' ' ')"
PYTHON="$(bash scripts/install-deps.sh --print python | tr '\n' ' ')"
DEV="$(bash scripts/install-deps.sh --print dev | tr '\n' ' ')"
exec /usr/bin/python3 - "$FRESH" "$CORE" "$PYTHON" "$DEV" "$@" <<'EOF'
import re, subprocess, sys, tempfile

fresh_list, core, python, dev, extra = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), sys.argv[4].split(), sys.argv[5:]
fresh = set()
for line in open(fresh_list):
    f = line.rstrip("\n").split("\t")
    if len(f) >= 3 and f[0] == "apt":
        fresh.add(f[1].split(":")[0])
stanzas = []
for st in open("/var/lib/dpkg/status").read().split("\n\n"):
    m = re.search(r"^Package: (\S+)", st, re.M)
    if m and m.group(1) in fresh and re.search(r"^Status: install ok installed", st, re.M):
        stanzas.append(st.strip())
status = tempfile.NamedTemporaryFile("w", suffix=".status", delete=False)
status.write("\n\n".join(stanzas) + "\n\n")
status.close()

sizes = {}  # (package, version) -> (installed KiB, download bytes)
def closure(pkgs):
    if not pkgs:
        return set()
    out = subprocess.run(["apt-get", "-s", "-o", f"Dir::State::status={status.name}", "install",
                          "--no-install-recommends", *pkgs], capture_output=True, text=True)
    if out.returncode:
        raise RuntimeError(f"apt-get -s failed for {pkgs}: {out.stderr.strip().splitlines()[-1]}")
    got = set(re.findall(r"^Inst (\S+) (?:\[\S+\] )?\((\S+)", out.stdout, re.M))
    unknown = [f"{p}={v}" for p, v in got if (p, v) not in sizes]
    if unknown:
        show = subprocess.run(["apt-cache", "show", "--no-all-versions", *unknown], capture_output=True, text=True).stdout
        for st in show.split("\n\n"):
            p = re.search(r"^Package: (\S+)", st, re.M)
            v = re.search(r"^Version: (\S+)", st, re.M)
            i = re.search(r"^Installed-Size: (\d+)", st, re.M)
            s = re.search(r"^Size: (\d+)", st, re.M)
            if p and v:
                sizes[(p.group(1), v.group(1))] = (int(i.group(1)) if i else 0, int(s.group(1)) if s else 0)
    return got

def mb(pkgs):
    return sum(sizes.get(p, (0, 0))[0] for p in pkgs) / 1024

def cell(pkgs):
    return f"{len(pkgs)} / {mb(pkgs):.0f}" if pkgs else "0 / 0"

everything = core + python + dev
full = closure(everything)
print(f"Fresh image: {len(stanzas)} packages ({fresh_list}); apt-get -s install --no-install-recommends.\n")
print("| package | group | alone: packages / MB | beyond all the others: packages / MB |")
print("|---|---|---:|---:|")
for group, pkgs in (("core", core), ("python", python), ("dev", dev)):
    for p in pkgs:
        alone = closure([p])
        beyond = full - closure([q for q in everything if q != p])
        print(f"| {p} | {group} | {cell(alone)} | {cell(beyond)} |")
for p in extra:
    try:
        print(f"| {p} | (not in the lists) | {cell(closure([p]))} | |")
    except RuntimeError as e:
        print(f"| {p} | (not in the lists) | not installable here ({e}) | |")
c = closure(core)
cp = closure(core + python)
print()
print(f"- `scripts/example.sh` (core): {cell(c)}")
print(f"- core + python (`install-deps.sh --python`): {cell(cp)}")
print(f"- `scripts/test.sh` on top of example.sh (python + dev): {cell(full - c)}; all together {cell(full)}")
print(f"- download for example.sh: {sum(sizes[x][1] for x in c) / 1e6:.0f} MB; for everything: "
      f"{sum(sizes[x][1] for x in full) / 1e6:.0f} MB")
EOF
