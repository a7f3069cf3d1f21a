// Renders every formula of markdown files with KaTeX, as a reader's markdown viewer would:
// `$$…$$` blocks in display mode, `$…$` inline, each with `throwOnError: true` and
// `strict: "error"` (so that text set in math mode fails too, not just unknown commands).
//
// usage: node scripts/katex_check.mjs FILE.md...   (a file named `-` is read from stdin)
// Prints one JSON object: {"formulas": N, "failures": [{file, line, tex, error}]}; exits 1 when
// a formula fails, 2 when KaTeX itself is missing (`npm install` in the repository root).

import { readFileSync } from "node:fs";

let katex;
try {
  katex = (await import("katex")).default;
} catch (e) {
  console.error(`katex is not installed (run \`npm install\` in the repository root): ${e.message}`);
  process.exit(2);
}

/** The formulas of one markdown text: {line, tex, display}. */
export function formulas(text) {
  const out = [];
  const lines = text.split("\n");
  let block = null; // an open $$ block: {line, parts}
  let fence = false;
  lines.forEach((raw, i) => {
    const n = i + 1;
    if (/^\s*(```|~~~)/.test(raw)) {
      fence = !fence;
      return;
    }
    if (fence) return;
    if (block) {
      if (raw.trim() === "$$") {
        out.push({ line: block.line, tex: block.parts.join("\n"), display: true });
        block = null;
      } else {
        block.parts.push(raw);
      }
      return;
    }
    if (raw.trim() === "$$") {
      block = { line: n, parts: [] };
      return;
    }
    // In a table row a `\|` is the cell text `|` (GFM unescapes it before the math is read).
    const line = raw.trimStart().startsWith("|") ? raw.replaceAll("\\|", "|") : raw;
    let j = 0;
    while (j < line.length) {
      const c = line[j];
      if (c === "`") {
        // A code span: skip to its closing run of backticks.
        const run = line.slice(j).match(/^`+/)[0];
        const end = line.indexOf(run, j + run.length);
        j = end < 0 ? line.length : end + run.length;
        continue;
      }
      if (c === "\\") {
        j += 2;
        continue;
      }
      if (c === "$") {
        const display = line[j + 1] === "$";
        const open = display ? 2 : 1;
        const close = findClose(line, j + open, display);
        if (close < 0) {
          out.push({ line: n, tex: line.slice(j), display, unclosed: true });
          return;
        }
        out.push({ line: n, tex: line.slice(j + open, close), display });
        j = close + open;
        continue;
      }
      j++;
    }
  });
  if (block) out.push({ line: block.line, tex: block.parts.join("\n"), display: true, unclosed: true });
  return out;
}

/** A `\\` outside any environment: KaTeX breaks the line there, LaTeX's `\[…\]` and `$…$`
 * do nothing with it (the formula runs on), so a reader of one of the two sees it wrong. */
function strayNewline(tex) {
  let depth = 0;
  for (let k = 0; k < tex.length; k++) {
    if (tex[k] !== "\\") continue;
    const rest = tex.slice(k + 1);
    if (rest.startsWith("begin{")) depth++;
    else if (rest.startsWith("end{")) depth--;
    else if (rest.startsWith("\\") && depth === 0) {
      return "\\\\ outside an environment: a line break KaTeX makes and LaTeX ignores";
    }
    k++;
  }
  return null;
}

function findClose(line, from, display) {
  for (let k = from; k < line.length; k++) {
    if (line[k] === "\\") {
      k++;
      continue;
    }
    if (line[k] !== "$") continue;
    if (display) {
      if (line[k + 1] === "$") return k;
    } else {
      return k;
    }
  }
  return -1;
}

const files = process.argv.slice(2);
const failures = [];
let count = 0;
for (const file of files) {
  const text = readFileSync(file === "-" ? 0 : file, "utf8");
  for (const f of formulas(text)) {
    count++;
    if (f.unclosed) {
      failures.push({ file, line: f.line, tex: f.tex, error: "unclosed $ delimiter" });
      continue;
    }
    if (f.tex.trim() === "") {
      failures.push({ file, line: f.line, tex: f.tex, error: "empty formula" });
      continue;
    }
    const newline = strayNewline(f.tex);
    if (newline) {
      failures.push({ file, line: f.line, tex: f.tex, error: newline });
      continue;
    }
    try {
      katex.renderToString(f.tex, { displayMode: f.display, throwOnError: true, strict: process.env.KATEX_STRICT ?? "error" });
    } catch (e) {
      failures.push({ file, line: f.line, tex: f.tex, error: e.message });
    }
  }
}
console.log(JSON.stringify({ formulas: count, failures }));
process.exit(failures.length ? 1 : 0);
