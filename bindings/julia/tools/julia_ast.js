// SPDX-License-Identifier: GPL-3.0-or-later
// Parses a Julia file with tree-sitter-julia and prints, as JSON, what
// check_binding.py checks against the C headers: every ccall, struct,
// const, @cfunction, method signature, call of `register` and include("file"),
// each with its line. Comments (`#` and `#= ... =#`) are comment nodes of the tree and
// never reach the output; texts are the tokens of a node without comments
// and whitespace. Exit 77 when the node modules are absent.
// Usage: node julia_ast.js NODE_MODULES_DIR FILE.jl
'use strict';
const fs = require('fs');
const path = require('path');
const parser = require(path.join(__dirname, 'tree_sitter_julia.js'))(process.argv[2]);
const text = fs.readFileSync(process.argv[3], 'utf8');
const tree = parser.parse(text, null, { bufferSize: Math.max(1 << 16, 2 * text.length) });

const isComment = (n) => n.type.endsWith('comment');
const named = (n) => n.namedChildren.filter((c) => !isComment(c));
// The tokens of a node, comments left out, whitespace dropped.
const flat = (n) => {
  if (isComment(n)) return '';
  if (n.childCount === 0) return n.text;
  return n.children.map(flat).join('');
};
const line = (n) => n.startPosition.row + 1;
const callee = (call) => {
  const f = named(call)[0];
  return f && f.type === 'identifier' ? f.text : null;
};
const args = (call) => {
  const list = named(call).find((c) => c.type === 'argument_list');
  return list ? named(list) : [];
};
const tupleItems = (n) => (n.type === 'tuple_expression' || n.type === 'parenthesized_expression'
  ? named(n).map(flat) : null);

const out = { errors: [], ccalls: [], structs: [], consts: [], cfunctions: [], methods: [], calls: [], guards: [],
              includes: [] };

// A method's name, parameter types and return type, from a call signature
// (possibly `f(...)::R`).
function signature(sig) {
  let ret = null;
  let call = sig;
  if (sig.type === 'typed_expression') {
    call = named(sig)[0];
    ret = flat(named(sig)[1]);
  }
  if (!call || call.type !== 'call_expression' || !callee(call)) return null;
  const params = args(call).filter((a) => a.type !== 'named_argument').map((a) => {
    if (a.type === 'typed_expression') return flat(named(a)[1]);
    if (a.type === 'unary_typed_expression') return flat(named(a)[0]);
    return null;
  });
  return { name: callee(call), params, ret };
}

// Error and missing nodes, also anonymous ones (a missing ")").
function syntaxErrors(n) {
  if (n.type === 'ERROR' || n.isMissing) {
    out.errors.push({ line: line(n), text: n.isMissing ? `missing ${n.type}` : n.text.slice(0, 60) });
  }
  if (n.hasError) for (const c of n.children) syntaxErrors(c);
}

function visit(n, enclosing) {
  if (isComment(n)) return;
  switch (n.type) {
    case 'call_expression': {
      const name = callee(n);
      if (name === 'ccall') {
        const a = args(n);
        out.ccalls.push({ line: line(n), enclosing, args: a.map(flat), types: a.length > 2 ? tupleItems(a[2]) : null });
      } else if (name === 'include') {
        // include("file.jl"): a file the checker reads too (a literal path only).
        const a = args(n);
        const lit = a.length === 1 && a[0].type === 'string_literal' &&
          named(a[0]).every((c) => c.type === 'content') ? a[0].text : null;
        out.includes.push({ line: line(n), enclosing, path: lit ? lit.slice(1, -1) : null, text: a.map((x) => x.text).join(',') });
      } else if (name && (name === 'register' || name.startsWith('gg_sim_observe') || name === 'gg_sim_set_restitution_callback')) {
        out.calls.push({ line: line(n), enclosing, callee: name, args: args(n).filter((a) => a.type !== 'named_argument').map(flat) });
      }
      break;
    }
    case 'binary_expression': {
      // `condition || error(...)`: a load-time guard (the 64-bit check).
      const parts = named(n);
      const op = n.children.find((c) => c.type === 'operator');
      if (op && op.text === '||' && parts.length === 3 && parts[2].type === 'call_expression' &&
          callee(parts[2]) === 'error') {
        out.guards.push({ line: line(n), enclosing, condition: flat(parts[0]) });
      }
      break;
    }
    case 'struct_definition': {
      const head = named(n).find((c) => c.type === 'type_head');
      const fields = named(n).filter((c) => c.type === 'typed_expression' || c.type === 'identifier')
        .map((c) => (c.type === 'identifier' ? [c.text, null] : [flat(named(c)[0]), flat(named(c)[1])]));
      out.structs.push({ line: line(n), name: head ? flat(head) : null,
                         mutable: n.children.some((c) => c.type === 'mutable'), fields });
      break;
    }
    case 'const_statement': {
      const asg = named(n).find((c) => c.type === 'assignment');
      if (asg) out.consts.push({ line: line(n), name: flat(named(asg)[0]), value: flat(named(asg)[named(asg).length - 1]) });
      break;
    }
    case 'macrocall_expression': {
      const m = named(n).find((c) => c.type === 'macro_identifier');
      if (m && flat(m) === '@cfunction') {
        const a = args(n);
        const parent = n.parent && n.parent.type === 'assignment' ? flat(named(n.parent)[0]) : null;
        out.cfunctions.push({ line: line(n), target: parent, function: a[0] ? flat(a[0]) : null,
                              ret: a[1] ? flat(a[1]) : null, params: a[2] ? tupleItems(a[2]) : null });
      }
      break;
    }
    case 'function_definition': {
      const sig = named(n).find((c) => c.type === 'signature');
      const s = sig && named(sig)[0] ? signature(named(sig)[0]) : null;
      if (s) {
        out.methods.push({ line: line(n), ...s });
        enclosing = s.name;
      }
      break;
    }
    case 'assignment': {
      const lhs = named(n)[0];
      const s = lhs ? signature(lhs) : null;
      if (s) {
        out.methods.push({ line: line(n), ...s });
        enclosing = s.name;
      }
      break;
    }
    default:
      break;
  }
  // A method's signature is no call: its children are visited, not it.
  const skip = new Set();
  if (n.type === 'function_definition') {
    const sig = named(n).find((c) => c.type === 'signature');
    if (sig) skip.add(sig.id);
  } else if (n.type === 'assignment' && named(n)[0] && signature(named(n)[0])) {
    skip.add(named(n)[0].id);
  }
  for (const c of n.namedChildren) if (!skip.has(c.id)) visit(c, enclosing);
}
syntaxErrors(tree.rootNode);
if (tree.rootNode.hasError && out.errors.length === 0) out.errors.push({ line: 1, text: 'parse error' });
visit(tree.rootNode, null);
console.log(JSON.stringify(out));
