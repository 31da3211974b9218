// SPDX-License-Identifier: GPL-3.0-or-later
// A tree-sitter parser for Julia, from the node modules CMake installs into
// the build tree; exits 77 (CTest's skip code here) when they are absent.
'use strict';
const path = require('path');

module.exports = function juliaParser(modules) {
  let Parser, Julia;
  try {
    Parser = require(path.resolve(modules, 'tree-sitter'));
    Julia = require(path.resolve(modules, 'tree-sitter-julia'));
  } catch (e) {
    console.log(`SKIPPED: tree-sitter or tree-sitter-julia not installed in ${modules} (${e.message})`);
    process.exit(77);
  }
  const parser = new Parser();
  parser.setLanguage(Julia);
  return parser;
};
