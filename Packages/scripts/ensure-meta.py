#!/usr/bin/env python3
"""Gives every file and folder Unity sees (package root files, Runtime/, Editor/, Tests/, Packages/) a .meta with a
stable, unique GUID and the importer Unity uses for its extension (an existing .meta with another importer is
rewritten, its GUID kept), and deletes orphan .meta files. Dot-folders are left alone: Unity ignores them. Samples~ is
ignored where it lies, but Unity copies each sample into Assets/ with its .meta files: without them every (re-)import
mints new GUIDs and breaks scene references, so the files and folders inside each sample get metas too.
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

# Unity imports these as TextAssets (Manual, "Text assets"); anything else unknown gets the DefaultImporter.
TEXT_ASSET = (".txt", ".html", ".htm", ".xml", ".bytes", ".json", ".csv", ".yaml", ".fnt", ".md")
# The package's scripted importers, by extension: the importer script's .meta holds the GUID the asset's .meta names.
SCRIPTED = {".sfset": "Editor/Import/SfSetImporter.cs", ".bvh": "Editor/Import/BvhImporter.cs"}

def importer_for(path):
    """The importer section name Unity writes for this path."""
    if os.path.isdir(path): return "DefaultImporter"
    ext = os.path.splitext(path)[1].lower()
    return {".cs": "MonoImporter", ".asmdef": "AssemblyDefinitionImporter", ".dll": "PluginImporter"}.get(ext) or \
        ("TextScriptImporter" if ext in TEXT_ASSET else "ScriptedImporter" if ext in SCRIPTED else "DefaultImporter")

def script_guid(rel):
    with open(os.path.join(ROOT, rel + ".meta")) as fh:
        for line in fh:
            if line.startswith("guid: "): return line.split()[1]
    raise SystemExit(f"ensure-meta: {rel}.meta has no guid")

def meta_text(path, rel, g=None):
    g = g or guid_for(rel)
    if os.path.isdir(path):
        return f"fileFormatVersion: 2\nguid: {g}\nfolderAsset: yes\nDefaultImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    ext = os.path.splitext(path)[1].lower()
    if ext == ".cs":
        return (f"fileFormatVersion: 2\nguid: {g}\nMonoImporter:\n  externalObjects: {{}}\n  serializedVersion: 2\n"
                "  defaultReferences: []\n  executionOrder: 0\n  icon: {instanceID: 0}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n")
    if ext == ".asmdef":
        return f"fileFormatVersion: 2\nguid: {g}\nAssemblyDefinitionImporter:\n  externalObjects: {{}}\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
    if ext == ".dll":
        # Editor only, explicitly referenced: no player carries it, and no project assembly sees it unless it asks.
        return (f"fileFormatVersion: 2\nguid: {g}\nPluginImporter:\n  externalObjects: {{}}\n  serializedVersion: 2\n  iconMap: {{}}\n"
                "  executionOrder: {}\n  defineConstraints: []\n  isPreloaded: 0\n  isOverridable: 0\n  isExplicitlyReferenced: 1\n"
                "  validateReferences: 1\n  platformData:\n  - first:\n      Any: \n    second:\n      enabled: 0\n      settings: {}\n"
                "  - first:\n      Editor: Editor\n    second:\n      enabled: 1\n      settings:\n        DefaultValueInitialized: true\n"
                "  userData: \n  assetBundleName: \n  assetBundleVariant: \n")
    if ext in SCRIPTED:
        return (f"fileFormatVersion: 2\nguid: {g}\nScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {{}}\n"
                "  serializedVersion: 2\n  userData: \n  assetBundleName: \n  assetBundleVariant: \n"
                f"  script: {{fileID: 11500000, guid: {script_guid(SCRIPTED[ext])}, type: 3}}\n")
    if ext in TEXT_ASSET:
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
    samples = os.path.join(ROOT, "Samples~")
    for sample in sorted(os.listdir(samples)) if os.path.isdir(samples) else []:
        base = os.path.join(samples, sample)
        if not os.path.isdir(base) or not visible(sample): continue
        assets.append(os.path.relpath(base, ROOT))  # the sample's own folder: Unity copies it with its .meta
        for dirpath, dirnames, filenames in os.walk(base):
            rel_dir = os.path.relpath(dirpath, ROOT)
            dirnames[:] = sorted(d for d in dirnames if visible(d))
            for n in dirnames + sorted(f for f in filenames if visible(f)):
                assets.append(os.path.join(rel_dir, n))
            for n in filenames:
                if n.endswith(".meta") and not os.path.exists(os.path.join(dirpath, n[:-5])):
                    os.remove(os.path.join(dirpath, n)); removed += 1
    fixed = 0
    for rel in assets:
        meta = os.path.join(ROOT, rel + ".meta")
        path = os.path.join(ROOT, rel)
        if not os.path.exists(meta):
            with open(meta, "w") as fh: fh.write(meta_text(path, rel))
            created += 1
            continue
        with open(meta) as fh: text = fh.read()
        if f"\n{importer_for(path)}:\n" not in text:
            guid = next(l.split()[1] for l in text.splitlines() if l.startswith("guid: "))
            with open(meta, "w") as fh: fh.write(meta_text(path, rel, guid))
            print(f"ensure-meta: {rel}.meta: importer set to {importer_for(path)}")
            fixed += 1
    print(f"ensure-meta: {created} created, {fixed} importers fixed, {removed} orphans removed, {len(assets)} assets")

if __name__ == "__main__":
    sys.exit(main())
