#!/usr/bin/env python3
"""Checks the mechanically checkable part of the naming rule (docs/conventions.md, "Names").

A function that acts is PascalCase, one that answers lowerCamelCase. Two cases
can be told from a declaration alone:
  - a function or method returning void acts: named lowerCamel, it is reported;
  - a const member function returning a value answers: named PascalCase, it is
    reported unless ALLOW below lists it (with the reason it acts).
The rest of the rule (a free function that answers, a non-const method that acts)
needs a reader.

    scripts/check-naming.py [ROOT]        the self-test, then scan the sources under ROOT: list
                                          file:line of each name against the rule, exit 1 (ctest `naming`)
    scripts/check-naming.py --self-test   the checker on inline snippets it must pass and fail
    scripts/check-naming.py --list FILE   every function declaration the scanner sees
"""
import os
import re
import sys

# Const member functions that act although they change nothing of their object.
ALLOW = {
    "Solve": "runs a solver, which may fail and reports through its result (LcpSolver, ExactPoundingSolver)",
    "DoSolve": "the hook behind Solve",
    "Run": "runs an analysis (SceneRunner::Run)",
    "Create": "a registry factory: marks the parameters it reads and rejects unread ones",
}
ALLOW_PREFIXES = ("Check", "Validate", "Require")  # throw when a condition fails

FOLDERS = ("lib", "elements", "materials", "contact", "integrators", "apps", "tests", "examples")
SKIP_DIRS = {".git", "corpus"}
KEYWORDS = {
    "if", "for", "while", "switch", "return", "sizeof", "alignof", "decltype", "static_assert", "noexcept",
    "requires", "catch", "throw", "new", "delete", "case", "else", "do", "co_return", "co_await", "typeid",
    "operator", "using", "typedef", "goto", "template", "explicit", "alignas", "static_cast", "const_cast",
    "dynamic_cast", "reinterpret_cast", "assert",
}
SPECIFIERS = {"static", "inline", "virtual", "constexpr", "consteval", "friend", "extern", "explicit"}
TOKEN = re.compile(r"[A-Za-z_]\w*|\d[\w.']*|::|->|&&|\[\[|\]\]|\S")


def strip(text):
    """Comments, string and character literals and preprocessor lines blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":  # a directive, with its continuation lines
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c in " \t":
            out.append(c)
            i += 1
            continue
        line_start = c == "\n"
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j]))
            i = j
        elif c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):  # 1'000 is a digit separator
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def tokens(text):
    line = 1
    pos = 0
    for m in TOKEN.finditer(text):
        line += text.count("\n", pos, m.start())
        pos = m.start()
        yield m.group(0), line


def declarations(text):
    """(line, name, return type, const, member-of-class) of each function declaration or definition."""
    toks = list(tokens(strip(text)))
    words = [t for t, _ in toks]
    # The braces that open a class body: `class|struct|union X ... {` with no `(` between.
    class_depth = []  # stack of booleans: is this brace a class body?
    in_class = []
    result = []
    start = 0  # index of the first token of the current statement
    i = 0
    paren_depth = 0
    while i < len(toks):
        w = words[i]
        if w == "(":
            paren_depth += 1
        elif w == ")":
            paren_depth -= 1
        if paren_depth > 0:
            i += 1
            continue
        if w == "{":
            head = words[start:i]
            is_class = any(k in head for k in ("class", "struct", "union")) and "(" not in head and "=" not in head \
                and "enum" not in head
            class_depth.append(is_class)
            start = i + 1
        elif w == "}":
            if class_depth:
                class_depth.pop()
            start = i + 1
        elif w == ";" or (w == ":" and i > 0 and words[i - 1] in ("public", "private", "protected")):
            start = i + 1
        elif re.match(r"[A-Za-z_]\w*$", w) and i + 1 < len(toks) and words[i + 1] == "(" and w not in KEYWORDS:
            decl = _declaration(words, start, i)
            if decl is not None:
                ret, after = decl, _close(words, i + 1)
                is_const = after < len(words) and words[after] == "const"
                member = bool(class_depth) and class_depth[-1] or (start < i and "::" in words[start:i]
                                                                    and words[i - 1] == "::")
                if ret == "auto":
                    j = after
                    while j < len(words) and words[j] not in ("->", "{", ";", "="):
                        j += 1
                    if j < len(words) and words[j] == "->":
                        k = j + 1
                        while k < len(words) and words[k] not in ("{", ";", "=", "requires"):
                            k += 1
                        ret = " ".join(words[j + 1:k])
                result.append((toks[i][1], w, ret, is_const, member))
        i += 1
    return result


def _close(words, open_index):
    depth = 0
    for j in range(open_index, len(words)):
        depth += {"(": 1, ")": -1}.get(words[j], 0)
        if depth == 0:
            return j + 1
    return len(words)


def _declaration(words, start, name_index):
    """The return type if words[start:name_index] (+ name) reads as a function declaration, else None."""
    head = words[start:name_index]
    # An out-of-line definition `T Class::name(`: drop the qualification.
    while len(head) >= 2 and head[-1] == "::" and re.match(r"[A-Za-z_]\w*$", head[-2]):
        head = head[:-2]
    if head and head[-1] in ("~", "::", "."):  # a destructor, or a member call
        return None
    # Drop template heads and attributes.
    out, depth, j = [], 0, 0
    while j < len(head):
        if head[j] == "template" and j + 1 < len(head) and head[j + 1] == "<":
            depth, j = 0, j + 1
            while j < len(head):
                depth += {"<": 1, ">": -1}.get(head[j], 0)
                j += 1
                if depth == 0:
                    break
            continue
        if head[j] == "[[":
            while j < len(head) and head[j] != "]]":
                j += 1
            j += 1
            continue
        if head[j] == "requires":  # a requires-clause of a template head: not handled, skip the statement
            return None
        out.append(head[j])
        j += 1
    out = [w for w in out if w not in SPECIFIERS]
    if not out:
        return None  # a constructor, or a call
    if any(w in ("=", "(", ")", "return", ".", "->", "<<", ",", "?", "!", "+", "-", "/", "|", "^", "%", "case",
                 "else", "throw", "new", "delete", "do", "{", "}", "[", "]", "using", "typedef", "#", "goto")
           for w in out if w != ","):
        return None
    if "," in out and not _inside_angles(out):
        return None
    if not (re.match(r"[A-Za-z_]\w*$", out[-1]) or out[-1] in (">", "*", "&", "&&")):
        return None
    if out[0] in KEYWORDS or out[-1] in KEYWORDS or out[-1] == "const" and len(out) == 1:
        return None
    if re.match(r"[A-Z][A-Z0-9_]+$", out[0]) and len(out) == 1 and out[0] not in ("T",):
        return None  # a macro call such as TEST(...)
    return " ".join(out)


def _inside_angles(ws):
    depth = 0
    for w in ws:
        depth += {"<": 1, ">": -1}.get(w, 0)
        if w == "," and depth <= 0:
            return False
    return True


def is_lower_camel(name):
    return name[0].islower()


def is_pascal(name):
    return name[0].isupper() and not re.match(r"[A-Z][A-Z0-9_]*$", name)  # not a constant or macro name


def allowed(name):
    return name in ALLOW or name.startswith(ALLOW_PREFIXES)


def violations(text):
    found = []
    for line, name, ret, is_const, member in declarations(text):
        if ret == "void" and is_lower_camel(name):
            found.append((line, name, "returns void (acts) but is lowerCamel"))
        elif is_const and member and ret != "void" and is_pascal(name) and not allowed(name):
            found.append((line, name, "a const member returning a value (answers) but is PascalCase"))
    return found


def sources(root):
    for folder in FOLDERS:
        for dirpath, dirs, files in os.walk(os.path.join(root, folder)):
            dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS)
            for f in sorted(files):
                if f.endswith((".hpp", ".h", ".cpp")):
                    yield os.path.join(dirpath, f)


SELF_TEST = [
    # (snippet, names that must be reported)
    ("void add(int x);", ["add"]),
    ("struct A { void markRead() const; int Count() const; int count() const; void Commit(); };",
     ["markRead", "Count"]),
    ("class B {\n public:\n  [[nodiscard]] double Length() const override { return 1; }\n};", ["Length"]),
    ("struct C { virtual double DoStiffness(int) const = 0; auto VelocityAt(double t) const -> double; };",
     ["DoStiffness", "VelocityAt"]),
    ("struct D { Result Solve(const Lcp& l) const; void CheckSize() const; bool ValidateAll() const; };", []),
    ("inline double HistoryRows(const Scene& s) { return 1.0; }", []),  # a free function: needs a reader
    ("template <class T>\nvoid forEach(T f) {}\nvoid Run() { foo(1); Vector r(3); x.add(2); }", ["forEach"]),
    ("struct E { E(int n); ~E(); explicit operator bool() const; bool operator==(const E&) const; };", []),
    ("void Foo::setLevel(int l) {}\nint Foo::Size() const { return 0; }", ["setLevel", "Size"]),
    ('// void commented(int);\nconst char* s = "void quoted();";\n#define M(x) void macro##x()\n', []),
    ("TEST(Suite, Name) { EXPECT_EQ(f(), 1); }\nstruct F : ::testing::Test { void SetUp() override; };", []),
    ("auto l = [](int x) { return x; };\nstatic void helper() {}", ["helper"]),
    ("struct G { [[noreturn]] void fail(const std::string& k) const; double Mass() const noexcept; };",
     ["fail", "Mass"]),
    ("struct H { SceneResult Run(const Scene& s) const;\n  std::string\n  Describe(int x)\n      const; };", ["Describe"]),
    ("int kMax() const;\nstruct I { static Options AverageAcceleration(); Matrix M() const; };", []),
]


def self_test(quiet=False):
    failures = 0
    for snippet, expected in SELF_TEST:
        got = [name for _, name, _ in violations(snippet)]
        if got != expected:
            failures += 1
            print(f"self-test FAILED: expected {expected}, got {got} for:\n{snippet}\n")
    if failures or not quiet:
        print(f"check-naming self-test: {len(SELF_TEST) - failures}/{len(SELF_TEST)} snippets as expected")
    return 1 if failures else 0


def main(argv):
    if argv[1:2] == ["--self-test"]:
        return self_test()
    if argv[1:2] == ["--list"]:
        for path in argv[2:]:
            with open(path, encoding="utf-8") as f:
                for line, name, ret, is_const, member in declarations(f.read()):
                    print(f"{path}:{line}: {ret} {name}(){' const' if is_const else ''}{' [member]' if member else ''}")
        return 0
    root = argv[1] if len(argv) > 1 else "."
    if self_test(quiet=True):
        return 1
    count = 0
    for path in sources(root):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for line, name, why in violations(text):
            print(f"{os.path.relpath(path, root)}:{line}: {name}: {why} (docs/conventions.md, \"Names\")")
            count += 1
    if count:
        print(f"check-naming: {count} names against the rule")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
