using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Text;

namespace MotionStyle.Cli.Tests.PackageTree;

/// <summary>
/// An assembly's public surface as sorted text, one line a type or member (public and protected, declared on the type),
/// so that a change to what players can call shows as a reviewed diff of an approved file rather than as a count.
/// </summary>
public static class PublicApiListing
{
    const BindingFlags Declared = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly;

    /// <summary>The listing of every exported type of <paramref name="assemblies"/>, types and their members sorted ordinally.</summary>
    public static string Of(params Assembly[] assemblies)
    {
        var sb = new StringBuilder();
        foreach (Type t in assemblies.SelectMany(a => a.GetExportedTypes()).OrderBy(t => t.FullName, StringComparer.Ordinal))
        {
            sb.Append(TypeLine(t)).Append('\n');
            foreach (string m in Members(t).OrderBy(m => m, StringComparer.Ordinal)) sb.Append("  ").Append(m).Append('\n');
        }
        return sb.ToString();
    }

    static string TypeLine(Type t)
    {
        string kind = t.IsEnum ? "enum" : t.IsInterface ? "interface" : t.IsValueType ? "struct"
            : typeof(Delegate).IsAssignableFrom(t) ? "delegate" : t.IsAbstract && t.IsSealed ? "static class"
            : t.IsAbstract ? "abstract class" : t.IsSealed ? "sealed class" : "class";
        var bases = new List<string>();
        if (t.BaseType != null && t.BaseType != typeof(object) && t.BaseType != typeof(ValueType) && t.BaseType != typeof(Enum)
            && !typeof(Delegate).IsAssignableFrom(t)) bases.Add(Name(t.BaseType));
        if (!t.IsEnum) bases.AddRange(t.GetInterfaces().Where(i => i.IsPublic || i.IsNestedPublic).Select(Name).OrderBy(n => n, StringComparer.Ordinal));
        return $"{kind} {Name(t)}" + (bases.Count > 0 ? " : " + string.Join(", ", bases) : "");
    }

    static IEnumerable<string> Members(Type t)
    {
        if (t.IsEnum)
        {
            foreach (FieldInfo f in t.GetFields(BindingFlags.Public | BindingFlags.Static))
                yield return $"{f.Name} = {Convert.ToInt64(f.GetRawConstantValue())}";
            yield break;
        }
        if (typeof(Delegate).IsAssignableFrom(t))
        {
            MethodInfo invoke = t.GetMethod("Invoke")!;
            yield return $"{Name(invoke.ReturnType)} Invoke({Parameters(invoke)})";
            yield break;
        }
        foreach (ConstructorInfo c in t.GetConstructors(Declared).Where(Visible))
            yield return $"{Access(c)}{(c.IsStatic ? "static " : "")}.ctor({Parameters(c)})";
        foreach (MethodInfo m in t.GetMethods(Declared).Where(m => Visible(m) && !m.IsSpecialName))
            yield return $"{Access(m)}{Modifiers(m)}{Name(m.ReturnType)} {m.Name}{GenericArguments(m)}({Parameters(m)})";
        foreach (MethodInfo m in t.GetMethods(Declared).Where(m => Visible(m) && m.IsSpecialName && m.Name.StartsWith("op_", StringComparison.Ordinal)))
            yield return $"{Access(m)}static {Name(m.ReturnType)} {m.Name}({Parameters(m)})";
        foreach (PropertyInfo p in t.GetProperties(Declared))
        {
            MethodInfo? get = p.GetMethod != null && Visible(p.GetMethod) ? p.GetMethod : null;
            MethodInfo? set = p.SetMethod != null && Visible(p.SetMethod) ? p.SetMethod : null;
            if (get == null && set == null) continue;
            MethodInfo any = (get ?? set)!;
            string index = p.GetIndexParameters().Length > 0 ? "[" + string.Join(", ", p.GetIndexParameters().Select(Parameter)) + "]" : "";
            string init = set != null && set.ReturnParameter.GetRequiredCustomModifiers().Any(m => m.Name == "IsExternalInit") ? "init" : "set";
            yield return $"{Access(any)}{Modifiers(any)}{Name(p.PropertyType)} {(index.Length > 0 ? "this" + index : p.Name)} {{ {(get != null ? "get; " : "")}{(set != null ? init + "; " : "")}}}";
        }
        foreach (FieldInfo f in t.GetFields(Declared).Where(f => f.IsPublic || f.IsFamily || f.IsFamilyOrAssembly))
            yield return $"{(f.IsPublic ? "public " : "protected ")}{(f.IsLiteral ? "const " : f.IsStatic ? "static " : "")}{(f.IsInitOnly ? "readonly " : "")}{Name(f.FieldType)} {f.Name}"
                + (f.IsLiteral ? " = " + Literal(f.GetRawConstantValue()) : "");
        foreach (EventInfo e in t.GetEvents(Declared).Where(e => e.AddMethod != null && Visible(e.AddMethod)))
            yield return $"{Access(e.AddMethod!)}event {Name(e.EventHandlerType!)} {e.Name}";
    }

    static bool Visible(MethodBase m) => m.IsPublic || m.IsFamily || m.IsFamilyOrAssembly;

    static string Access(MethodBase m) => m.IsPublic ? "public " : "protected ";

    static string Modifiers(MethodInfo m) =>
        m.IsStatic ? "static " : m.IsAbstract ? "abstract " : m.IsVirtual && !m.IsFinal ? (m.GetBaseDefinition() != m ? "override " : "virtual ") : "";

    static string GenericArguments(MethodInfo m) => m.IsGenericMethodDefinition ? "<" + string.Join(", ", m.GetGenericArguments().Select(Constrained)) + ">" : "";

    static string Constrained(Type g)
    {
        var c = new List<string>();
        if ((g.GenericParameterAttributes & GenericParameterAttributes.NotNullableValueTypeConstraint) != 0) c.Add("struct");
        c.AddRange(g.GetGenericParameterConstraints().Where(x => x != typeof(ValueType)).Select(Name));
        return c.Count > 0 ? $"{g.Name} : {string.Join(", ", c)}" : g.Name;
    }

    static string Parameters(MethodBase m) => string.Join(", ", m.GetParameters().Select(Parameter));

    static string Parameter(ParameterInfo p)
    {
        Type type = p.ParameterType;
        string prefix = "";
        if (type.IsByRef)
        {
            type = type.GetElementType()!;
            prefix = p.IsOut ? "out " : p.IsIn ? "in " : "ref ";
        }
        if (p.GetCustomAttributes(typeof(ParamArrayAttribute), false).Length > 0) prefix = "params ";
        string value = p.HasDefaultValue ? " = " + Literal(p.DefaultValue) : "";
        return $"{prefix}{Name(type)} {p.Name}{value}";
    }

    static string Literal(object? v) => v switch
    {
        null => "null",
        string s => "\"" + s + "\"",
        bool b => b ? "true" : "false",
        IFormattable f => f.ToString(null, System.Globalization.CultureInfo.InvariantCulture),
        _ => v.ToString() ?? "",
    };

    static string Name(Type t)
    {
        if (t.IsGenericParameter) return t.Name;
        if (t.IsArray) return Name(t.GetElementType()!) + "[" + new string(',', t.GetArrayRank() - 1) + "]";
        if (t.IsByRef) return Name(t.GetElementType()!) + "&";
        if (t.IsPointer) return Name(t.GetElementType()!) + "*";
        Type? nullable = Nullable.GetUnderlyingType(t);
        if (nullable != null) return Name(nullable) + "?";
        string simple = t.Name.IndexOf('`') is int tick and >= 0 ? t.Name.Substring(0, tick) : t.Name;
        string name = t.IsNested ? Name(t.DeclaringType!) + "." + simple : (t.Namespace != null ? t.Namespace + "." : "") + simple;
        if (!t.IsGenericType) return name;
        Type[] args = t.GetGenericArguments();
        if (t.IsNested && t.DeclaringType!.IsGenericType) args = args.Skip(t.DeclaringType.GetGenericArguments().Length).ToArray();
        return args.Length > 0 ? name + "<" + string.Join(", ", args.Select(Name)) + ">" : name;
    }
}
