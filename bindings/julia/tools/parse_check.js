// SPDX-License-Identifier: GPL-3.0-or-later
// Parse Julia sources with tree-sitter-julia and fail on any ERROR or
// MISSING node, printing where. Exit 77 (CTest's skip code here) when the
// node modules are absent.
// Usage: node parse_check.js NODE_MODULES_DIR FILE.jl...
'use strict';
const fs = require('fs');
const path = require('path');
const parser = require(path.join(__dirname, 'tree_sitter_julia.js'))(process.argv[2]);
let bad = 0;
for (const file of process.argv.slice(3)) {
  const text = fs.readFileSync(file, 'utf8');
  const tree = parser.parse(text, null, { bufferSize: Math.max(1 << 16, 2 * text.length) });
  const problems = [];
  const walk = (node) => {
    if (node.type === 'ERROR' || node.isMissing) {
      problems.push(`${file}:${node.startPosition.row + 1}:${node.startPosition.column + 1}: ` +
                    `${node.isMissing ? 'missing ' + node.type : 'syntax error'}: ` +
                    JSON.stringify(text.slice(node.startIndex, Math.min(node.endIndex, node.startIndex + 60))));
    }
    if (node.hasError) for (const child of node.children) walk(child);
  };
  walk(tree.rootNode);
  if (tree.rootNode.hasError && problems.length === 0) problems.push(`${file}: parse error`);
  problems.forEach((p) => console.log(p));
  console.log(`${file}: ${tree.rootNode.descendantCount ?? ''} nodes, ${problems.length} errors`);
  bad += problems.length;
}
process.exit(bad ? 1 : 0);
