#!/usr/bin/env python3
"""Checks every `exact` string of asym's JSON documents the way a user pastes it into SymPy.

Usage:
    asym derive degenerate --n 2 --format json | python3 scripts/check_sympy.py -
    python3 scripts/check_sympy.py doc1.json doc2.json ...
    python3 scripts/check_sympy.py --bundle tour.json   # [{"command": ..., "document": ...}, ...]
    python3 scripts/check_sympy.py --only value,rounding --bundle tour.json

For EVERY key named `exact`, anywhere in a document (inside lists too), it asserts:

  * it is `null` or a non-empty string ("no exact value" is `null`, never `""`; a list of
    formulas is a defect: each should be its own labelled entry);
  * the string holds no Python comment and parses with plain `sympy.sympify(s)` (no locals)
    to one SymPy expression (not a list or tuple);
  * no name in it is a Python keyword or resolves to a SymPy object the author did not mean:
    a name listed in the document's `symbols` table or a parameter name must parse as a plain
    Symbol; a Greek letter SymPy takes for a function (zeta, gamma, beta) is accepted only
    applied, as the intended function (`gamma(n)`), never standing alone for a parameter;
    other SymPy names must be among the functions and constants the notation uses
    (`INTENDED`: no `E`, `I`, `N`, `S`, `Q` standing for a modulus or a force); no undefined
    function is applied (`C_i(zeta)` would be an `AppliedUndef`);
  * every free symbol is listed in the document's top-level `symbols` table;
  * where the entry has a numeric `value` and the expression has no free symbols once the
    document's numeric `parameters` are substituted (a parameter binds the symbol of the same
    name, or the symbol whose `symbols` entry names it as `"parameter"`), the exact value
    N (SymPy, 40 digits) satisfies |N - value| <= error + 2 ulp(value); when `error` is 0,
    `value` must be the correctly rounded f64 of the exact value, decided from a rigorous
    decimal interval (SymPy's evalf at rising precision, rounded through exact fractions,
    until both ends of the interval round to the same f64).

`--only CHECK,...` reports only the failures of the named checks (the names in the table's
`check` column), e.g. `value,rounding` for the numbers alone.

Prints a summary table of the failures (document, JSON path, check, detail) and exits 1 if
there is any, 0 otherwise; exit 3 if SymPy is missing (the Rust test reports it loudly).
"""

import json
import keyword
import math
import sys
import tokenize
from fractions import Fraction
from io import StringIO

try:
    import sympy
    from sympy.core.function import AppliedUndef
except ImportError:  # pragma: no cover - reported by the caller
    print("check_sympy: SymPy is not installed (pip install sympy)", file=sys.stderr)
    sys.exit(3)

# SymPy names a formula may use on purpose: the functions and constants of the notation.
INTENDED = {
    "pi", "oo", "sqrt", "csc", "sec", "cot", "sin", "cos", "tan", "asin", "acos", "atan",
    "sinh", "cosh", "tanh", "log", "exp", "Integral", "Sum", "Derivative", "Rational",
    "Integer", "Float", "Abs", "EulerGamma", "Ci", "Si", "gamma", "factorial", "binomial",
}

GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "lamda", "mu", "nu", "xi", "omicron", "rho", "sigma", "tau", "upsilon", "phi",
    "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma",
    "Upsilon", "Phi", "Psi", "Omega",
}

_RESOLVED = {}


def resolves_to_symbol(name):
    """Whether `name` alone, as plain sympify reads it, is a Symbol of that name."""
    if name not in _RESOLVED:
        try:
            obj = sympy.sympify(name)
            _RESOLVED[name] = isinstance(obj, sympy.Symbol) and obj.name == name
        except Exception:  # keywords (lambda) and the like
            _RESOLVED[name] = False
    return _RESOLVED[name]


def names_in(s):
    """The identifiers of `s` (each with whether it is called, i.e. followed by `(`) and
    whether `s` holds a comment, by Python's tokenizer."""
    names, comment = [], False
    toks = []
    try:
        toks = [t for t in tokenize.generate_tokens(StringIO(s).readline)]
    except (tokenize.TokenError, IndentationError, SyntaxError):
        pass
    for i, tok in enumerate(toks):
        if tok.type == tokenize.NAME:
            called = i + 1 < len(toks) and toks[i + 1].string == "("
            names.append((tok.string, called))
        elif tok.type == tokenize.COMMENT:
            comment = True
    return names, comment


# evalf's working precision is capped by `maxn` (100 digits by default): an exact value that
# cancels more than that (the journal's C_2 = a + b*sqrt(r) at eps = 1e-160 loses 160 digits)
# would read as zero. The cap is raised so that evalf reaches the digits it is asked for.
MAXN = 20000


def ulp(x):
    return math.ulp(x) if x != 0 else math.ulp(0.0)


def correctly_rounded(expr):
    """The correctly rounded f64 of the real constant `expr`, or None if undecided by 400 digits.

    evalf at `dps` digits is accurate to about one unit of its last digit; an interval of
    1000 such units either side is safe, and its ends are rounded exactly (Fraction -> float
    is correctly rounded)."""
    for dps in (60, 120, 400):
        v = sympy.N(expr, dps, maxn=MAXN)
        if not v.is_real or not v.is_Number:
            return None
        f = Fraction(sympy.Rational(v).p, sympy.Rational(v).q)
        if f == 0:
            # A zero at this precision: either exactly zero (the value must be 0.0) or tiny.
            if expr.equals(0):
                return 0.0
            continue
        rad = abs(f) * Fraction(1, 10 ** (dps - 3))
        lo, hi = float(f - rad), float(f + rad)
        if lo == hi:
            return lo + 0.0
    return None


CHECKS = {
    "document", "symbols table", "list", "type", "empty", "comment", "keyword", "sympy name",
    "parse", "undefined function", "free symbol", "value", "rounding",
}


class Checker:
    def __init__(self, only=None):
        self.only = only
        self.failures = []  # (document, path, check, detail)
        self.counts = {"exact": 0, "null": 0, "parsed": 0, "evaluated": 0, "rounded": 0, "unbound": 0}

    def fail(self, doc, path, check, detail):
        assert check in CHECKS, check
        if self.only is not None and check not in self.only:
            return
        self.failures.append((doc, path, check, detail))

    def document(self, label, doc):
        if not isinstance(doc, dict):
            self.fail(label, "", "document", "not a JSON object")
            return
        symbols = doc.get("symbols")
        if not isinstance(symbols, dict):
            self.fail(label, "symbols", "symbols table", "the document has no top-level `symbols` table")
            symbols = {}
        params = doc.get("parameters") if isinstance(doc.get("parameters"), dict) else {}
        self.walk(label, doc, "", symbols, params)

    def walk(self, label, x, path, symbols, params):
        if isinstance(x, dict):
            for k, v in x.items():
                p = f"{path}.{k}" if path else k
                if k == "exact":
                    self.entry(label, x, p, symbols, params)
                else:
                    self.walk(label, v, p, symbols, params)
        elif isinstance(x, list):
            for i, v in enumerate(x):
                self.walk(label, v, f"{path}[{i}]", symbols, params)

    def entry(self, label, entry, path, symbols, params):
        s = entry["exact"]
        self.counts["exact"] += 1
        if s is None:
            self.counts["null"] += 1
            return
        if isinstance(s, list):
            self.fail(label, path, "list", f"`exact` is a list of {len(s)}: each should be its own labelled entry")
            return
        if not isinstance(s, str):
            self.fail(label, path, "type", f"`exact` is a {type(s).__name__}, not a string or null")
            return
        if s.strip() == "":
            self.fail(label, path, "empty", '`exact` is "": no exact value is null')
            return
        names, comment = names_in(s)
        if comment or "#" in s:
            self.fail(label, path, "comment", f"holds a Python comment: {s[s.find('#'):][:60]!r}")
        for name, called in sorted(set(names)):
            if keyword.iskeyword(name):
                self.fail(label, path, "keyword", f"`{name}` is a Python keyword")
            elif resolves_to_symbol(name):
                continue
            elif name in symbols or name in params:
                self.fail(label, path, "sympy name", f"`{name}` is a symbol's name but SymPy reads {sympy.sympify(name)!r}")
            elif name in GREEK and name != "pi" and not (called and name in INTENDED):
                # A Greek letter that SymPy takes for a function (zeta, gamma, beta) stands for
                # a parameter unless it is applied as the intended function, e.g. gamma(n).
                self.fail(label, path, "sympy name", f"`{name}` reads as SymPy's {sympy.sympify(name)!r}, not a symbol")
            elif name not in INTENDED:
                self.fail(label, path, "sympy name", f"`{name}` resolves to SymPy's {sympy.sympify(name)!r}, not an intended function")
        try:
            e = sympy.sympify(s)
        except Exception as err:
            self.fail(label, path, "parse", f"{type(err).__name__}: {str(err)[:80]}")
            return
        if not isinstance(e, sympy.Expr):
            self.fail(label, path, "parse", f"parses to a {type(e).__name__}, not one expression")
            return
        self.counts["parsed"] += 1
        undef = sorted({str(f.func) for f in e.atoms(AppliedUndef)})
        if undef:
            self.fail(label, path, "undefined function", f"applies undefined function(s) {', '.join(undef)}")
        free = sorted(str(v) for v in e.free_symbols)
        missing = [v for v in free if v not in symbols]
        if missing:
            self.fail(label, path, "free symbol", f"{', '.join(missing)} not in the `symbols` table")
        self.numeric(label, entry, path, e, symbols, params)

    def numeric(self, label, entry, path, e, symbols, params):
        value, error = entry.get("value"), entry.get("error")
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            return
        if not isinstance(error, (int, float)) or isinstance(error, bool):
            return
        subs = {}
        for v in e.free_symbols:
            key = v.name
            meta = symbols.get(v.name)
            if isinstance(meta, dict) and isinstance(meta.get("parameter"), str):
                key = meta["parameter"]
            p = params.get(key)
            if isinstance(p, (int, float)) and not isinstance(p, bool):
                # The user's decimal, exactly (the shortest repr is what was typed).
                subs[v] = sympy.Rational(repr(p)) if isinstance(p, float) else sympy.Integer(p)
        if subs:
            e = e.subs(subs)
        if e.free_symbols or e.has(sympy.Integral):
            # A value at a point whose symbols the document does not bind: not comparable.
            self.counts["unbound"] += 1
            return
        n40 = sympy.N(e, 40, maxn=MAXN)
        if not n40.is_real:
            self.fail(label, path, "value", f"the exact value {n40} is not real")
            return
        self.counts["evaluated"] += 1
        exact = Fraction(sympy.Rational(n40).p, sympy.Rational(n40).q)
        gap = abs(exact - Fraction(value))
        allowed = Fraction(error) + 2 * Fraction(ulp(value))
        if gap > allowed:
            self.fail(label, path, "value", f"value {value!r} differs from the exact {sympy.N(e, 20)} by {float(gap):.3g} > error {error:.3g} + 2 ulp")
            return
        if error == 0:
            want = correctly_rounded(e)
            if want is None:
                self.fail(label, path, "rounding", "could not decide the correctly rounded f64")
                return
            self.counts["rounded"] += 1
            if want != value:
                off = round((value - want) / ulp(want))
                self.fail(label, path, "rounding", f"value {value!r} is not the correctly rounded {want!r} ({off:+d} ulp) though error is 0")


def main(argv):
    docs = []
    args = list(argv)
    bundle, only = False, None
    while args and args[0].startswith("--"):
        if args[0] == "--bundle":
            bundle = True
            args = args[1:]
        elif args[0] == "--only" and len(args) > 1:
            only = set(args[1].split(","))
            unknown = only - CHECKS
            if unknown:
                print(f"check_sympy: unknown check(s) {sorted(unknown)}; known: {sorted(CHECKS)}", file=sys.stderr)
                return 2
            args = args[2:]
        else:
            print(__doc__, file=sys.stderr)
            return 2
    for a in args or ["-"]:
        text = sys.stdin.read() if a == "-" else open(a, encoding="utf-8").read()
        data = json.loads(text)
        if bundle:
            docs.extend((d["command"], d["document"]) for d in data)
        else:
            docs.append((a, data))
    c = Checker(only)
    for label, doc in docs:
        c.document(label, doc)
    n = c.counts
    print(
        f"check_sympy: {len(docs)} documents, {n['exact']} `exact` entries ({n['null']} null), "
        f"{n['parsed']} parsed, {n['evaluated']} evaluated against `value`, "
        f"{n['rounded']} error-0 values checked for correct rounding "
        f"({n['unbound']} values not compared: free symbols no parameter binds); "
        f"{len(c.failures)} failures"
    )
    if c.failures:
        by_check = {}
        for f in c.failures:
            by_check[f[2]] = by_check.get(f[2], 0) + 1
        print("failures by check: " + ", ".join(f"{k} {v}" for k, v in sorted(by_check.items())))
        w_doc = max(len(f[0]) for f in c.failures)
        w_path = max(len(f[1]) for f in c.failures)
        print(f"{'document':<{w_doc}} | {'path':<{w_path}} | check | detail")
        for doc, path, check, detail in c.failures:
            print(f"{doc:<{w_doc}} | {path:<{w_path}} | {check} | {detail}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
