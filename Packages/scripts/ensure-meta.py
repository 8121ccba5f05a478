#!/usr/bin/env python3
"""Gives every file and folder Unity sees (package root files, Runtime/, Editor/, Tests/, Packages/) a .meta with a
stable, unique GUID, and deletes orphan .meta files. Samples~ and dot-folders are left alone: Unity ignores them.
Packages/ (the .NET build) needs metas too: a git-installed package is immutable, and Unity logs a warning for every
path in it without a .meta (and writes the missing metas into an embedded or local checkout). Its asmdef's impossible
define constraint keeps Unity from compiling any of it. Paths git ignores (local build or test output) are skipped:
a git install never contains them. Run from anywhere: python3 Packages/scripts/ensure-meta.py"""
import hashlib, os, subprocess, sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TOP_FILES = ["package.json", "README.md", "CHANGELOG.md", "LICENSE.md"]
TOP_FOLDERS = ["Runtime", "Editor", "Tests", "Packages"]

def guid_for(rel):
    return hashlib.md5(("com.motionstyle.features/" + rel).encode()).hexdigest()

def meta_text(path, rel):
    g = guid_for(rel)
    if os.path.isdir(path):
        return f"fileFormatVersion: 2\nguid: {g}\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    ext = os.path.splitext(path)[1].lower()
    if ext == ".cs":
        return (f"fileFormatVersion: 2\nguid: {g}\nMonoImporter:\n  externalObjects: {{}}\n  serializedVersion: 2\n"
                "  defaultReferences: []\n  executionOrder: 0\n  icon: {instanceID: 0}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n")
    if ext == ".asmdef":
        return f"fileFormatVersion: 2\nguid: {g}\nAssemblyDefinitionImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    if ext in (".md", ".json", ".txt"):
        return f"fileFormatVersion: 2\nguid: {g}\nTextScriptImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    return f"fileFormatVersion: 2\nguid: {g}\nDefaultImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"

def visible(name):
    return not (name.startswith(".") or name.endswith("~") or name.endswith(".meta"))

def ignored_by_git():
    """Relative paths git ignores under ROOT (folders end with '/'); empty outside a git checkout."""
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "-z", "--others", "--ignored", "--exclude-standard", "--directory"],
                             capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return set()
    return {p for p in out.split("\0") if p}

def main():
    created = removed = 0
    assets = []
    ignored = ignored_by_git()
    def wanted(rel, is_dir):
        return (rel + "/" if is_dir else rel) not in ignored
    for f in TOP_FILES:
        if os.path.exists(os.path.join(ROOT, f)): assets.append(f)
    for top in TOP_FOLDERS:
        base = os.path.join(ROOT, top)
        if not os.path.isdir(base): continue
        assets.append(top)
        for dirpath, dirnames, filenames in os.walk(base):
            rel_dir = os.path.relpath(dirpath, ROOT)
            for d in dirnames:
                if d in ("bin", "obj"):  # build output belongs in .artifacts/; the tree test fails on it, so no meta
                    print(f"ensure-meta: warning: build output folder {os.path.join(rel_dir, d)} where Unity looks; delete it")
            dirnames[:] = sorted(d for d in dirnames if visible(d) and d not in ("bin", "obj") and wanted(os.path.join(rel_dir, d), True))
            for n in dirnames + sorted(f for f in filenames if wanted(os.path.join(rel_dir, f), False)):
                if visible(n):
                    assets.append(os.path.join(rel_dir, n))
            for n in filenames:
                if n.endswith(".meta") and not os.path.exists(os.path.join(dirpath, n[:-5])):
                    os.remove(os.path.join(dirpath, n)); removed += 1
    for rel in assets:
        meta = os.path.join(ROOT, rel + ".meta")
        if not os.path.exists(meta):
            with open(meta, "w") as fh: fh.write(meta_text(os.path.join(ROOT, rel), rel))
            created += 1
    print(f"ensure-meta: {created} created, {removed} orphans removed, {len(assets)} assets")

if __name__ == "__main__":
    sys.exit(main())
