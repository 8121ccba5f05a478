// Debian's Mono 6.8 class libraries are compiled with mcs, which emits `ref readonly` returns (ReadOnlySpan<T>'s
// indexer, ...) without modreq(System.Runtime.InteropServices.InAttribute); Roslyn-compiled callers reference them with
// it, so that Mono throws MissingMethodException at the first call. This rewrites only the signatures of member
// references that point into the base class library (scope netstandard / mscorlib / System.*), dropping that modreq;
// no method body, type or definition is touched. Unity's Mono does not need it (it runs Roslyn-compiled span code).
// From ../shared/tools/mono-bench/patcher (MIT), the harness of the 2026-12-21 Mono review.
//
// Usage: MotionStyle.MonoSignaturePatch MONO_MSCORLIB.dll FOLDER ASSEMBLY...
// Patches each named assembly in FOLDER in place, only where MONO_MSCORLIB's ReadOnlySpan<T>.get_Item lacks the modreq.
using Mono.Cecil;

static class Program
{
    const string InAttribute = "System.Runtime.InteropServices.InAttribute";

    static int Main(string[] args)
    {
        if (args.Length < 3)
        {
            Console.Error.WriteLine("usage: MotionStyle.MonoSignaturePatch MONO_MSCORLIB.dll FOLDER ASSEMBLY...");
            return 2;
        }
        if (!RuntimeLacksModreq(args[0]))
        {
            Console.WriteLine($"{args[0]}: ReadOnlySpan<T>.get_Item carries modreq(InAttribute); no patch needed");
            return 0;
        }
        for (int i = 2; i < args.Length; i++) Patch(Path.Combine(args[1], args[i]));
        return 0;
    }

    static bool RuntimeLacksModreq(string mscorlib)
    {
        using var module = ModuleDefinition.ReadModule(mscorlib);
        TypeDefinition span = module.GetType("System.ReadOnlySpan`1");
        MethodDefinition getItem = span?.Methods.FirstOrDefault(m => m.Name == "get_Item");
        return getItem != null && !getItem.ReturnType.FullName.Contains(InAttribute, StringComparison.Ordinal);
    }

    static bool IsBcl(TypeReference t)
    {
        while (t is TypeSpecification ts) t = ts.ElementType;
        string scope = t.Scope?.Name ?? "";
        return scope == "netstandard" || scope == "mscorlib" || scope.StartsWith("System", StringComparison.Ordinal);
    }

    static TypeReference Strip(TypeReference t, ref int n)
    {
        if (t is RequiredModifierType r && r.ModifierType.FullName == InAttribute) { n++; return Strip(r.ElementType, ref n); }
        if (t is ByReferenceType br) { var e = Strip(br.ElementType, ref n); return e == br.ElementType ? t : new ByReferenceType(e); }
        return t;
    }

    static void Patch(string path)
    {
        var resolver = new DefaultAssemblyResolver();
        resolver.AddSearchDirectory(Path.GetDirectoryName(Path.GetFullPath(path)));
        string pdb = Path.ChangeExtension(path, ".pdb");
        int total = 0;
        string temp = path + ".patched";
        using (var module = ModuleDefinition.ReadModule(path, new ReaderParameters { AssemblyResolver = resolver, ReadSymbols = File.Exists(pdb) }))
        {
            // The references the method bodies use (GetMemberReferences() hands out other objects than the operands).
            var refs = new HashSet<MethodReference>(ReferenceEqualityComparer.Instance);
            foreach (TypeDefinition t in module.GetTypes())
                foreach (MethodDefinition md in t.Methods)
                    if (md.HasBody)
                        foreach (var ins in md.Body.Instructions)
                            if (ins.Operand is MethodReference r && r is not MethodDefinition) refs.Add(r);
            foreach (MethodReference mr0 in refs)
            {
                MethodReference mr = mr0 is GenericInstanceMethod gim ? gim.ElementMethod : mr0;
                if (!IsBcl(mr.DeclaringType)) continue;
                mr.ReturnType = Strip(mr.ReturnType, ref total);
                foreach (ParameterDefinition p in mr.Parameters) p.ParameterType = Strip(p.ParameterType, ref total);
            }
            module.Write(temp, new WriterParameters { WriteSymbols = module.HasSymbols });
        }
        File.Move(temp, path, true);
        if (File.Exists(Path.ChangeExtension(temp, ".pdb"))) File.Move(Path.ChangeExtension(temp, ".pdb"), pdb, true);
        Console.WriteLine($"{Path.GetFileName(path)}: {total} modreq(InAttribute) dropped from BCL member references");
    }
}
