#!/usr/bin/env python3
# Writes the table-driven tests of test/errors/ (lexer, parser, lower, readers, ir-parser,
# rig, engine, maya .test; limits.test, real-life.test and tools.test are written by hand).
# Each case is an input, the token the diagnostic must point at, and the message the
# compiler's source builds. The expected line:column, caret and underline come from where
# that token is in the input, computed here, independently of rigc. Run it after editing the
# tables:  python3 test/errors/make_tests.py
import os, re
OUT = os.path.dirname(os.path.abspath(__file__))

def fc_literal(line):
    # A source line as a FileCheck pattern: literal, with {{ and [[ escaped.
    out = ''
    i = 0
    while i < len(line):
        two = line[i:i+2]
        if two in ('{{', '[['):
            out += '{{' + re.escape(two) + '}}'
            i += 2
        else:
            out += line[i]
            i += 1
    return '{{^}}' + out + '{{$}}'

def caret(line_bytes, col, length):
    # Columns count bytes; the renderer copies tabs of the source line before the caret.
    pad = ''.join('\t' if b == 9 else ' ' for b in line_bytes[:col-1])
    tilde = '~{%d}' % (length - 1) if length > 1 else ''
    def spaces(n):  # POSIX regex repetition counts stop at 255
        return ''.join(' {%d}' % min(200, n - i) for i in range(0, n, 200))
    pad_re = re.sub(r' +', lambda m: spaces(len(m.group(0))), pad)
    return '{{^' + pad_re + r'\^' + tilde + '$}}'

class Case:
    def __init__(self, name, ext, text, line, token, message, length=None, nth=0, severity='error',
                 cmd='compile', extra='', note=None, wflag=None):
        self.__dict__.update(locals())

def write(fname, header, cases, setup=''):
    lines = ['# ' + h for h in header.strip().split('\n')]
    lines.append('# Generated from a table (expected positions are where each offending token is).')
    lines.append('# RUN: rm -rf %t && split-file %s %t' + setup)
    sections = []
    for i, c in enumerate(cases):
        p = 'C%d' % i
        src = c.text.encode('utf-8') if isinstance(c.text, str) else c.text
        srcline = src.split(b'\n')[c.line - 1]
        if srcline.endswith(b'\r'):
            srcline = srcline[:-1]
        tok = c.token.encode('utf-8')
        at = -1
        for _ in range(c.nth + 1):
            at = srcline.find(tok, at + 1)
        assert at >= 0, (c.name, c.token)
        col = at + 1
        length = c.length if c.length is not None else len(tok)
        f = '%%t/%s.%s' % (c.name, c.ext)
        o = '%%t/%s.out' % c.name
        if c.severity == 'error':
            lines.append('# RUN: not %%rigc %s %s%s -o %s 2>&1 | FileCheck %%s --strict-whitespace --check-prefix=%s' % (c.cmd, f, c.extra, o, p))
            lines.append('# RUN: not test -e %s' % o)
        else:
            lines.append('# RUN: %%rigc %s %s%s -o %s 2>&1 | FileCheck %%s --strict-whitespace --check-prefix=%s' % (c.cmd, f, c.extra, o, p))
        # A warning prints its name, as support/Warnings.def spells it.
        message = c.message + (' [-W%s]' % c.wflag if c.wflag else '')
        lines.append('# %s: {{^.*/}}%s.%s:%d:%d: %s: %s{{$}}' % (p, c.name, c.ext, c.line, col, c.severity, re.sub(r'(\{\{|\[\[)', lambda m: '{{' + re.escape(m.group(0)) + '}}', message)))
        if len(srcline) > 512:
            # Shown as a 512-byte window from max(0, col-1-256), with '...' where cut.
            begin = max(0, col - 1 - 256)
            shown = (b'...' if begin else b'') + srcline[begin:begin + 512] + (b'...' if begin + 512 < len(srcline) else b'')
            lines.append('# %s-NEXT: %s' % (p, fc_literal(shown.decode('utf-8', 'replace'))))
            srcline = b' ' * (3 if begin else 0) + srcline[begin:begin + 512]
            col = col - begin + (3 if begin else 0)
        elif srcline:
            lines.append('# %s-NEXT: %s' % (p, fc_literal(srcline.decode('utf-8', 'replace'))))
        else:
            lines.append('# %s-EMPTY:' % p)
        lines.append('# %s-NEXT: %s' % (p, caret(srcline, col, length)))
        if c.note:
            lines.append('# %s-NEXT: {{.*}}note: %s' % (p, c.note))
        sections.append((c.name + '.' + c.ext, src))
    body = '\n'.join(lines) + '\n'
    for n, s in sections:
        body += '#--- ' + n + '\n'
        body = body.encode('utf-8') if isinstance(body, str) else body
        body += s if s.endswith(b'\n') else s + b'\n'
        body = body.decode('utf-8', 'surrogateescape')
    with open(os.path.join(OUT, fname), 'w', encoding='utf-8', errors='surrogateescape', newline='') as fh:
        fh.write(body)

def X(ixp, o='o0="A.tx"', i='i0="B.ty"'):
    return '<rig>\n  <expression id="e" ixp="%s" %s %s/>\n</rig>\n' % (ixp, o, i)

lexer = [
    Case('unterminated-comment', 'expr', 'A.tx = 1; /* never closed\n', 1, '/*', "unterminated '/*' comment"),
    Case('unexpected-character', 'expr', 'A.tx = B.ty @ 2;\n', 1, '@', "unexpected character '@'"),
    Case('control-character', 'expr', 'A.tx = B.ty\x01 * 2;\n', 1, '\x01', 'unexpected control character 0x01'),
    Case('malformed-number', 'expr', 'A.tx = 12abc;\n', 1, '12abc', "malformed number '12abc'"),
    Case('exponent-without-digits', 'expr', 'A.tx = 1e+x;\n', 1, '1e', "malformed number '1e': exponent has no digits"),
    Case('input-without-bracket', 'xml', X('.O[0] = .I + 1;'), 2, '.I', "expected '[' after '.I' (write .I[n])", length=3),  # '.I' and the blank where '[' belongs
    Case('input-without-index', 'xml', X('.O[0] = .I[x];'), 2, '.I[', "expected an index in '.I[...]'"),
    Case('input-unclosed', 'xml', X('.O[0] = .I[0 + 1;'), 2, '.I[0', "expected ']' to close '.I['", length=5),  # up to the blank where ']' belongs
    Case('input-index-too-large', 'xml', X('.O[0] = .I[5000];'), 2, '.I[5000]', "index 5000 in '.I[...]' is larger than 4095"),
    Case('dollar-alone', 'expr', 'A.tx = $ + 1;\n', 1, '$', "expected a variable name after '$'"),
    Case('node-not-plug', 'expr', 'A.tx = ns:Driver + 1;\n', 1, 'ns:Driver', "'ns:Driver' names a node, not a plug (write Node.attribute)"),
    Case('plug-bad-bracket', 'expr', 'A.tx = B.weight[x];\n', 1, '[', "expected '[digits]' in plug name"),
]
write('lexer.test', '''
Every diagnostic of frontend/Lexer.cpp not already tested elsewhere (test/frontend:
unterminated string, unexpected '$', NUL and 0xff bytes), with its location and caret.''', lexer)

parser = [
    Case('unmatched-brace', 'expr', 'A.tx = B.ty;\n}\n', 2, '}', "unmatched '}'"),
    Case('vector-component-assign', 'expr', 'vector $v = <<1, 2, 3>>;\n$v.x = 5;\nA.tx = $v.y;\n', 2, '$v.x', "MEL cannot assign a vector component ('$v.x'); assign the whole vector, e.g. $v = <<$v.x, 5.5, $v.z>>"),
    Case('vector-component-name', 'expr', 'vector $v = <<1, 2, 3>>;\nA.tx = $v.w;\n', 2, '$v.w', "'.w' is not a vector component: write .x, .y or .z"),
    Case('vector-literal-two', 'expr', 'A.tx = mag(<<1, 2>>);\n', 1, '>>', "expected ',' between the components of a vector literal, found '>>'"),
    Case('shift-right', 'expr', 'A.tx = B.ty >> 2;\n', 1, '>>', "'>>' closes a MEL vector literal (<<x, y, z>>); there is no shift operator"),
    Case('matrix-variable', 'expr', 'matrix $m[3][3];\nA.tx = 1;\n', 1, 'matrix', "matrix variables are not supported: the runtime computes scalars and vectors only"),
    Case('switch-fallthrough', 'expr', 'switch (B.tx) {\n  case 1: A.tx = 1;\n  case 2: A.tx = 2; break;\n}\n', 3, 'case', "the clause above falls through into this one: rigc lowers a switch to an if/else chain, so end that clause with 'break;' (clauses may share labels: 'case 1: case 2:')"),
    Case('switch-nested-break', 'expr', 'switch (B.tx) {\n  case 1: if (B.ty > 0) break; A.tx = 1; break;\n}\n', 2, 'break', "'break' must end a switch clause: rigc lowers a switch to an if/else chain, so a 'break' inside a nested statement cannot be followed"),
    Case('switch-after-break', 'expr', 'switch (B.tx) {\n  case 1: A.tx = 1; break; A.ty = 2;\n}\n', 2, 'A.ty', "statement after 'break' is never run"),
    Case('switch-bad-label', 'expr', 'switch (B.tx) {\n  A.tx = 1;\n}\n', 2, 'A.tx', "expected 'case', 'default' or '}' in the switch, found 'A.tx'"),
    Case('case-outside-switch', 'expr', 'case 1: A.tx = 1;\n', 1, 'case', "'case' outside a switch"),
    Case('break-outside', 'expr', 'A.tx = 1;\nbreak;\n', 2, 'break', "'break' outside a switch or loop"),
    Case('break-in-loop', 'expr', 'for ($i = 0; $i < 3; $i++) {\n  if ($i == 1) break;\n}\nA.tx = 1;\n', 2, 'break', "'break' is not supported in a loop: rigc unrolls loops whose trip count it can prove, so a loop must run until its condition is false"),
    Case('continue-in-loop', 'expr', 'for ($i = 0; $i < 3; $i++) {\n  continue;\n}\nA.tx = 1;\n', 2, 'continue', "'continue' is not supported in a loop: rigc unrolls loops, write the rest of the body under an 'if'"),
    Case('for-without-condition', 'expr', 'for ($i = 0;; $i++) A.tx = 1;\n', 1, '; $i', "a 'for' loop without a condition never ends", length=1),
    Case('for-in', 'expr', 'for ($x in $list) A.tx = 1;\n', 1, 'in', "'for ... in' loops over an array: arrays are not supported"),
    Case('python-command', 'expr', 'A.tx = python("1");\n', 1, 'python', "MEL command 'python' is not supported: it runs Python code at evaluation time"),
    Case('vector-script', 'expr', 'A.tx = dotProduct(B.tx, B.ty, 0);\n', 1, 'dotProduct', "MEL command 'dotProduct' is not supported: it is a MEL script on float arrays; write dot(vector1, vector2)"),
    Case('noise', 'expr', 'A.tx = noise(B.tx);\n', 1, 'noise', "'noise' is not supported: it is deterministic in Maya, but Autodesk does not publish the noise function it computes, so rigc cannot reproduce its values"),
    Case('sphrand', 'expr', 'A.t = sphrand(1);\n', 1, 'sphrand', "'sphrand' is not supported: it returns a new random vector on every evaluation"),
    Case('seed', 'expr', 'A.tx = seed(1);\n', 1, 'seed', "'seed' is not supported: it sets the random generator's state, which persists between evaluations"),
    Case('vector-arity', 'expr', 'A.tx = rot(<<1, 0, 0>>, <<0, 1, 0>>);\n', 1, 'rot', "'rot' takes 3 arguments (point, axis, angle); got 2"),
    Case('missing-semicolon-decl', 'expr', 'float $a = 1 A.tx = $a;\n', 1, 'A.tx', "expected ';' after the declaration, found 'A.tx'"),
    Case('prefix-increment', 'expr', 'float $a = 1;\n++$a;\nA.tx = $a;\n', 2, '++', "prefix '++' is not supported; write '$x = $x + 1;'"),
    Case('assign-to-input', 'xml', X('.I[0] = 1; .O[0] = 2;'), 2, '.I[0]', "cannot assign to input '.I[0]': inputs are read-only"),
    Case('expected-statement', 'expr', 'A.tx = 1;\n) A.ty = 2;\n', 2, ')', "expected a statement (an assignment to .O[n], Node.attr or $local, a declaration, 'if' or a block), found ')'"),
    Case('unused-call', 'expr', 'sin(B.ty);\nA.tx = 1;\n', 1, 'sin', "the result of 'sin(...)' is not used; assign it to an output or a local"),
    Case('plug-without-node', 'expr', 'translateX = B.ty;\n', 1, 'translateX', "'translateX' has no node: write plugs as Node.translateX (the expression's default object is not known here)"),
    Case('unclosed-block', 'expr', 'if (B.ty > 0) {\n  A.tx = 1;\n', 3, '', "expected '}' before end of input", length=1, note="to match this '{'"),
    Case('decl-without-name', 'expr', 'float = 2;\nA.tx = 1;\n', 1, '=', "expected a variable name ($name) after 'float', found '='"),
    Case('array-variable', 'expr', 'float $a[3];\nA.tx = 1;\n', 1, '[', "array variables are not supported: the runtime computes scalars and vectors only"),
    Case('expected-assign', 'expr', 'A.tx + 1;\n', 1, '+', "expected '=' after plug name 'A.tx', found '+'"),
    Case('assign-in-expression', 'expr', 'A.tx = (B.ty = 1);\n', 1, '= 1', "'=' assigns and cannot be used inside an expression; write '==' to compare", length=1),
    Case('shift-operator', 'expr', 'A.tx = B.ty << 2;\n', 1, '<<', "'<<' opens a MEL vector literal (<<x, y, z>>) and cannot follow a value (there is no shift operator)"),
    Case('keyword-as-value', 'expr', 'A.tx = else;\n', 1, 'else', "keyword 'else' cannot be used as a value"),
    Case('unknown-name', 'expr', 'A.tx = foo + 1;\n', 1, 'foo', "unknown name 'foo': write plugs as Node.attribute, locals as $name, and calls as name(...)"),
]
write('parser.test', '''
Diagnostics of frontend/Parser.cpp not already tested in test/frontend (syntax-errors.expr,
unsupported-mel.expr, unknown-function.expr, arity.expr), with location and caret.''', parser)

lower = [
    Case('redeclared-type', 'expr', 'float $a = 1;\nint $a = 2;\nA.tx = $a;\n', 2, '$a', "'$a' is redeclared with a different type", note='previous declaration is here'),
    Case('redeclared', 'expr', 'float $a = 1;\nfloat $a = 2;\nA.tx = $a;\n', 2, '$a', "redeclaration of '$a'; this is an assignment to the existing variable", severity='warning', wflag='redeclaration'),
    Case('read-output', 'xml', X('.O[0] = 1; .O[1] = .O[0] + 1;', o='o0="A.tx" o1="A.ty"'), 2, '.O[0] +', "cannot read output '.O[0]': outputs are write-only (use a local variable to reuse the value)", length=5),
    Case('component-of-float', 'expr', 'float $v = 1;\nA.tx = $v.x;\n', 2, '$v.x', "'$v' is a float, not a vector: only a vector has components (.x .y .z)"),
    Case('vector-condition', 'expr', 'vector $v = <<1, 2, 3>>;\nif ($v) A.tx = 1;\n', 2, '$v', "a vector cannot be a condition; use a component (.x) or mag(...)"),
    Case('vector-argument', 'expr', 'vector $v = <<1, 2, 3>>;\nA.tx = sin($v);\n', 2, '$v', "a vector cannot be argument 1 of 'sin'; use a component (.x) or mag(...)"),
    Case('vector-comparison', 'expr', 'vector $v = <<1, 2, 3>>;\nA.tx = B.tx < $v;\n', 2, '$v', "a vector cannot be an operand of '<'; use a component (.x) or mag(...)"),
    Case('vector-in-vector', 'expr', 'vector $v = <<1, 2, 3>>;\nA.t = <<1, $v, 2>>;\n', 2, '$v', "a vector cannot be a vector's component; use a component (.x) or mag(...)"),
    Case('vector-cast', 'expr', 'vector $v = <<1, 2, 3>>;\nA.tx = (int)$v;\n', 2, '$v', "a vector cannot be cast to a scalar; use a component (.x) or mag(...)"),
    Case('divide-by-vector', 'expr', 'vector $v = <<1, 2, 3>>;\nA.t = 1 / $v;\n', 2, '$v', "a vector can be divided by a scalar only, not by a vector"),
    Case('cross-of-scalars', 'expr', 'A.tx = B.tx ^ 2;\n', 1, 'B.tx', "'^' is the cross product of two vectors (MEL has no power operator; write pow(base, exponent))"),
    Case('ternary-mixed', 'expr', 'vector $v = <<1, 2, 3>>;\nA.t = B.tx > 0 ? $v : 1;\n', 2, '1;', "the other arm of this '?:' is a vector: write both arms as vectors (<<s, s, s>>) or both as scalars", length=1),
    Case('vector-builtin-scalar', 'expr', 'A.tx = mag(B.tx);\n', 1, 'B.tx', "argument 1 of 'mag' must be a vector (mag(vector))"),
    Case('hermite-vector-mixed', 'expr', 'vector $v = <<1, 2, 3>>;\nA.t = hermite($v, $v, 1, $v, 0.5);\n', 2, '1,', "argument 3 of 'hermite' must be a vector in its vector form, hermite(vector start, vector end, vector tan1, vector tan2, float parameter)", length=1),
    Case('hermite-vector-param', 'expr', 'vector $v = <<1, 2, 3>>;\nA.t = hermite($v, $v, $v, $v, $v);\n', 2, '$v)', "argument 5 of 'hermite' must be a scalar in its vector form, hermite(vector start, vector end, vector tan1, vector tan2, float parameter)", length=2),
    Case('rot-angle-vector', 'expr', 'vector $v = <<1, 2, 3>>;\nA.t = rot($v, $v, $v);\n', 2, '$v)', "argument 3 of 'rot' must be a scalar (rot(point, axis, angle))", length=2),
    Case('vector-to-float', 'expr', 'vector $v = <<1, 2, 2>>;\nfloat $f = $v;\nA.tx = $f;\n', 2, '$v', "a vector stored in float '$f' becomes its magnitude, as in Maya; write mag(...) to say so, or a component (.x)", severity='warning', wflag='vector-to-scalar'),
    Case('vector-to-plug', 'expr', 'A.tx = <<1, 2, 2>>;\n', 1, '<<', "a vector stored in a scalar plug becomes its magnitude, as in Maya; write mag(...) to say so, or a component (.x)", severity='warning', wflag='vector-to-scalar'),
    Case('loop-not-constant', 'expr', 'for ($i = 0; $i < B.tx; $i++)\n  A.tx = $i;\n', 1, '$i <', "the loop condition is not a constant: rigc unrolls a loop, so its trip count must follow from constants (literals and locals holding them)", length=2),
    Case('loop-becomes-non-constant', 'expr', 'int $n = 3;\nwhile ($n > 0) $n = $n - B.tx;\nA.tx = $n;\n', 2, '$n >', "the loop condition is not a constant: rigc unrolls a loop, so its trip count must follow from constants (literals and locals holding them)", length=2),
    Case('loop-too-long', 'expr', 'float $s = 0;\nfor ($i = 0; $i < 600; $i++) $s += $i;\nfor ($j = 0; $j < 600; $j++) $s += $j;\nA.tx = $s;\n', 3, 'for', "loop runs more than 1024 iterations (all loops of the expression together): rigc unrolls loops, up to that many"),
]
write('lower.test', '''
Diagnostics of frontend/Lower.cpp not already tested in test/frontend (undeclared-local,
read-assigned-plug, division-by-zero, int-division-warning), with location and caret.''', lower)

readers = [
    Case('no-ixp', 'xml', '<rig>\n  <expression id="e" o0="A.tx"/>\n</rig>\n', 2, '<expression', "<expression> element has no 'ixp' attribute (the expression text)"),
    Case('bad-init', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = 1;" o0="A.tx" init="0 abc"/>\n</rig>\n', 2, '0 abc', "invalid number 'abc' in the 'init' attribute", length=1),
    Case('plug-index-too-large', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = 1;" o0="A.tx" i5000="B.ty"/>\n</rig>\n', 2, 'B.ty', "attribute 'i5000' has an index larger than 4095", length=1),
    # Plug names are checked where they enter (rigc/PlugName.h), at the byte; i0="" is no plug.
    Case('empty-plug', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = .I[0];" i0="" o0="A.tx"/>\n</rig>\n', 2, '" o0', "attribute 'i0' names no plug (an empty plug name); write Node.attribute", length=1),
    Case('bad-plug-byte', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = .I[0];" i0="B.t-y" o0="A.tx"/>\n</rig>\n', 2, '-y', "plug name 'B.t-y' has byte 0x2D ('-') at offset 3; plug names are ASCII letters, digits and _ : | . [ ]", length=1),
    Case('bad-plug-byte-reference', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = .I[0];" i0="B&#233;.ty" o0="A.tx"/>\n</rig>\n', 2, '&#233;', "plug name 'B\\xC3\\xA9.ty' has byte 0xC3 at offset 1; plug names are ASCII letters, digits and _ : | . [ ]", length=1),
    Case('long-plug', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = 1;" o0="' + 'N' * 1030 + '.tx"/>\n</rig>\n', 2, 'N', "plug name '" + 'N' * 77 + "...' is 1033 bytes long; at most 1024 fit", nth=1024),
    # Plug attributes are numbered without a gap (fuzz_commands found i0 and i2 compiled with an
    # invented plug for the slot between them, which rigc eval refused).
    Case('input-gap', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = .I[0];" i0="B.ty" i2="C.tz" o0="A.tx"/>\n</rig>\n', 2, 'C.tz', "attribute 'i2' is given but 'i1' is not: an <expression>'s inputs are numbered i0, i1, ... without a gap", length=1),
    Case('output-gap', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = 1;" o0="A.tx" o3="A.tz"/>\n</rig>\n', 2, 'A.tz', "attribute 'o3' is given but 'o1' is not: an <expression>'s outputs are numbered o0, o1, ... without a gap", length=1),
    # Values come from one reading of the file, with XML's rules for '&'.
    Case('bare-ampersand', 'xml', X('.O[0] = .I[0] > 0 && .I[0] < 1;'), 2, '&&', "'&' in an XML attribute must start a reference (&amp; &lt; &gt; &quot; &apos; &#N; &#xN;): write '&' as '&amp;' ('&&' as '&amp;&amp;')", length=1),
    Case('reference-to-nul', 'xml', X('.O[0] = 1;&#0;'), 2, '&#0;', "character reference '&#0;' is not a character (XML allows 1 to 0x10FFFF)", length=1),
    # Content tinyxml2 would drop, and a DTD rigc does not read.
    Case('element-after-root', 'xml', '<rig>\n  <expression ixp=".O[0] = 1;" o0="A.tx"/>\n</rig>\n<expression ixp=".O[0] = 2;" o0="B.tx"/>\n', 4, '<expression', "an element after the root element 'rig' ended: an XML document ends with its root element (remove it, or move it inside)", length=1),
    Case('text-after-root', 'xml', '<rig>\n  <expression ixp=".O[0] = 1;" o0="A.tx"/>\n</rig> trailing words\n', 3, 'trailing', "text after the root element 'rig' ended: an XML document ends with its root element (remove it, or move it inside)", length=1),
    Case('doctype-subset', 'xml', '<!DOCTYPE rig [ <!ENTITY d "2"> ]>\n<rig>\n  <expression ixp=".O[0] = 1;" o0="A.tx"/>\n</rig>\n', 1, '[', "a DOCTYPE with an internal subset ('[...]') is not supported: rigc reads no DTD, so its entities would be left unexpanded", length=1),
    Case('extra-init', 'xml', '<rig>\n  <expression id="e" ixp=".O[0] = 1;" o0="A.tx" init="1 2"/>\n</rig>\n', 2, '<expression', "'init' has 2 values but the expression has 1 output(s); the extra values are ignored", length=1, severity='warning', wflag='extra-init'),
    Case('named-plug-in-ixp', 'xml', X('.O[0] = B.ty;'), 2, 'B.ty', "named plug 'B.ty' in internal expression text: internal text reads inputs as .I[n]"),
    Case('named-output-in-ixp', 'xml', X('A.tx = 1;'), 2, 'A.tx', "named plug 'A.tx' in internal expression text: internal text writes outputs as .O[n]"),
    Case('internal-ref-in-expr', 'expr', 'A.tx = .I[0];\n', 1, '.I[0]', "internal reference '.I[0]' in Expression Editor text; write the plug name (Node.attribute)"),
    Case('internal-out-in-expr', 'expr', '.O[0] = 1;\n', 1, '.O[0]', "internal reference '.O[0]' in Expression Editor text; write the plug name (Node.attribute)"),
    # A plug name over 1024 bytes in Expression Editor text, at its 1025th byte.
    Case('long-plug-expr', 'expr', 'A.tx = ' + 'N' * 1030 + '.ty;\n', 1, 'N', "plug name '" + 'N' * 77 + "...' is 1033 bytes long; at most 1024 fit", nth=1024),
]
write('readers.test', '''
Diagnostics of frontend/Readers.cpp (XML export and Expression Editor text) not already tested
in test/frontend, with location and caret.''', readers)

INIT = lambda v: '<rig>\n  <expression id="e" ixp=".O[0] = 1;" o0="A.tx" init="%s"/>\n</rig>\n' % v
numbers = [
    Case('literal-too-large', 'expr', 'A.tx = B.ty * 1e39;\n', 1, '1e39', "number '1e39' is out of range: the largest float32 is 3.4028235e38"),
    Case('literal-double-not-float', 'expr', 'A.tx = 1e308 * 10;\n', 1, '1e308', "number '1e308' is out of range: the largest float32 is 3.4028235e38"),
    Case('literal-past-double', 'expr', 'A.tx = 1e400;\n', 1, '1e400', "number '1e400' is out of range: the largest float32 is 3.4028235e38"),
    Case('literal-just-past-max', 'expr', 'A.tx = 3.4028236e38;\n', 1, '3.4028236e38', "number '3.4028236e38' is out of range: the largest float32 is 3.4028235e38"),
    Case('literal-int-too-large', 'xml', X('.O[0] = 999999999999999999999999999999999999999;'), 2, '999999999999999999999999999999999999999', "number '999999999999999999999999999999999999999' is out of range: the largest float32 is 3.4028235e38"),
    Case('literal-underflow', 'expr', 'A.tx = B.ty + 1e-50;\n', 1, '1e-50', "number '1e-50' is below the smallest float32 (1.4e-45) and reads as 0", severity='warning', wflag='float-underflow'),
    Case('init-inf', 'xml', INIT('inf'), 2, 'inf', "init value 'inf' is not a finite float32 number (at most 3.4028235e38 in magnitude)", length=1),
    Case('init-nan', 'xml', INIT('nan'), 2, 'nan', "init value 'nan' is not a finite float32 number (at most 3.4028235e38 in magnitude)", length=1),
    Case('init-too-large', 'xml', INIT('1e39'), 2, '1e39', "init value '1e39' is not a finite float32 number (at most 3.4028235e38 in magnitude)", length=1),
    # The values the program computes with, in float32 (a cast to long long printed
    # -9223372036854775808/7): 1e20 / 7 = 1.4285715e19; float32(1e11) = 99999997952, / 3 rounds
    # to 33333331968 (shortest spelling 33333332000).
    Case('int-division-large', 'expr', 'A.tx = 99999999999999999999/7;\n', 1, '/', "integer division 1e20/7 is 1.4285715e19 in MEL; write 1e20/7 for a fraction", severity='warning', wflag='integer-division'),
    Case('int-division-float-rounded', 'expr', 'A.tx = 100000000000/3;\n', 1, '/', "integer division 100000000000/3 is 33333332000 in MEL; write 100000000000.0/3 for a fraction", severity='warning', wflag='integer-division'),
    # bake-constants (at -O2, the default) folds finite constants to infinity or NaN with a warning.
    Case('fold-to-inf', 'expr', 'A.tx = 1.0/(1-1);\n', 1, '/', "constant div(1, 0) is inf in float32", severity='warning', wflag='constant-overflow'),
    Case('fold-overflow', 'expr', 'A.tx = 1e38*10;\n', 1, '*', "constant mul(1e38, 10) is inf in float32", severity='warning', wflag='constant-overflow'),
    Case('fold-to-nan', 'expr', 'A.tx = 2 + sqrt(-1);\n', 1, 'sqrt', "constant sqrt(-1) is nan in float32", length=1, severity='warning', wflag='constant-overflow'),
]
write('numbers.test', '''
Numbers that do not fit in float32 (issue 14, section 5): literals past its range are errors at
the literal, init values that are not finite float32 numbers are errors, folding finite constants
to inf or NaN is a warning with the values, and the integer-division warning prints the float32
values the program computes.''', numbers)

ir_cases = [
    Case('name-after-sigil', 'rir', 'expr @f() -> ("x" init 0) {\n  % = const 1\n  output 0, %0\n}\n', 2, '%', "expected a name after '%'", cmd='opt'),
    Case('unknown-escape', 'rir', 'expr @f("a\\q") -> ("x" init 0) {\n  %0 = const 1\n  output 0, %0\n}\n', 1, '\\q', "unknown escape sequence in string", length=1, cmd='opt'),
    Case('expected-number', 'rir', 'expr @f() -> ("x" init 0) {\n  %0 = const x\n  output 0, %0\n}\n', 2, 'x', "expected a number after 'const', found 'x'", cmd='opt'),
    Case('input-index-negative', 'rir', 'expr @f("a") -> ("x" init 0) {\n  %0 = input -1\n  output 0, %0\n}\n', 2, '-1', "an input index must be a non-negative integer, got '-1'", cmd='opt'),
    Case('expected-instruction', 'rir', 'expr @f() -> ("x" init 0) {\n  const 1\n  output 0, %0\n}\n', 2, 'const', "expected an instruction, 'output' or '}', found 'const'", cmd='opt'),
    Case('value-after-comma', 'rir', 'expr @f() -> ("x" init 0) {\n  %0 = const 1\n  %1 = add %0, \n  output 0, %1\n}\n', 4, 'output', "expected a value after ',', found 'output'", cmd='opt'),
    Case('output-twice', 'rir', 'expr @f() -> ("x" init 0) {\n  %0 = const 1\n  output 0, %0\n  output 0, %0\n}\n', 4, '0', "output 0 is assigned twice", cmd='opt'),
    Case('curve-no-table', 'rir', 'expr @f("a") -> ("x" init 0) {\n  %0 = input 0\n  %1 = curve %0\n  output 0, %1\n}\n', 4, 'output', "expected '(' to open the table, found 'output'", cmd='opt'),
    Case('curve-table-unsorted', 'rir', 'expr @f("a") -> ("x" init 0) {\n  %0 = input 0\n  %1 = curve %0 (2, 0, 0, 0, 0, 0, 5, 1, 0, 1, 0, 0, 0, 0)\n  output 0, %1\n}\n', 3, '(', "bad table for 'curve': a curve's key times are not strictly increasing at key 1", cmd='opt'),
    Case('curve-table-short', 'rir', 'expr @f("a") -> ("x" init 0) {\n  %0 = input 0\n  %1 = curve %0 (2, 0, 0, 0, 0, 0, 0, 1, 0, 1)\n  output 0, %1\n}\n', 3, '(', "bad table for 'curve': a curve of 2 keys needs 14 values, only 10 are left in the constant table", cmd='opt'),
    Case('curve-table-infinity', 'rir', 'expr @f("a") -> ("x" init 0) {\n  %0 = input 0\n  %1 = curve %0 (1, 2, 0, 0, 0, 0, 0, 1)\n  output 0, %1\n}\n', 3, '(', "bad table for 'curve': a curve's infinity mode must be 0, 1, 3, 4 or 5", cmd='opt'),
]
write('ir-parser.test', '''
Diagnostics of ir/Parser.cpp (rigc opt on textual IR) not already tested in test/ir
(parse-errors.rir, syntax-errors.rir, verify-errors.rir), with location and caret.''', ir_cases)

TWO = '<rig>\n  <expression id="a" ixp=".O[0] = .I[0] * 2;" o0="A.tx" i0="B.ty"/>\n  <expression id="b" ixp=".O[0] = .I[0] + 1;" o0="A.tx" i0="B.tz"/>\n</rig>\n'
CYC = '<rig>\n  <expression id="a" ixp=".O[0] = .I[0] * 2;" o0="A.tx" i0="B.ty"/>\n  <expression id="b" ixp=".O[0] = .I[0] + 1;" o0="B.ty" i0="A.tx"/>\n</rig>\n'
TWICE = '<rig>\n  <expression id="a" ixp=".O[0] = 1; .O[1] = 2;" o0="A.tx" o1="A.tx"/>\n</rig>\n'
# A.tx and A.translateX are one plug (rigc/PlugName.h): written under both spellings is written twice.
TWO_SPELLINGS = '<rig>\n  <expression id="a" ixp=".O[0] = 1; .O[1] = 2;" o0="A.tx" o1="A.translateX"/>\n</rig>\n'
MANY = '<rig>\n  <expression id="wide" ixp=".O[0] = ' + ' + '.join('.I[%d]' % i for i in range(300)) + ';" o0="A.tx" ' + ' '.join('i%d="B%d.ty"' % (i, i) for i in range(300)) + '/>\n</rig>\n'
# Rig errors are located at the expression's text (the function's location).
rig = [
    Case('duplicate-output', 'xml', TWO, 3, '.O[0]', "plug 'A.translateX' is written by both '@a' and '@b'", length=1),
    Case('written-twice', 'xml', TWICE, 2, '.O[0]', "plug 'A.translateX' is written twice by '@a'", length=1),
    Case('written-twice-two-spellings', 'xml', TWO_SPELLINGS, 2, '.O[0]', "plug 'A.translateX' is written twice by '@a'", length=1),
    Case('missing-input', 'xml', '<rig>\n  <expression id="a" ixp=".O[0] = .I[0] * 2;" o0="A.tx" i0="Nobody.ty"/>\n</rig>\n', 2, '.O[0]', "missing input 'Nobody.translateY' (read by '@a')", length=1, cmd='eval', extra=' --inputs %t/empty.json'),
    Case('too-many-inputs', 'xml', MANY, 2, '.O[0]', "expression '@wide' has 300 inputs; at most 256 fit in one expression", length=1),
]
write('rig.test', '''
Rig-level diagnostics (ir/Rig.cpp, backend/RigFile.cpp, backend/Bytecode.cpp): two expressions
writing one plug (both named), a plug a rig reads that nothing provides (at eval time), and
the bytecode's per-expression limits. Dependency cycles are tested in test/eval.''', rig,
      setup=" && echo '{}' > %t/empty.json")

# The engine convention of a rig description (frontend/RigDescription.cpp): each value is
# checked where it stands; the pose of a column-vector engine has its translation in 3, 7, 11.
RIG = lambda engine, units='': ('{\n  "engine": %s,%s\n  "joints": [{"name": "Shoulder", "parent": null}],\n'
                                '  "animated": ["Shoulder"],\n  "expressions": "pad.expr"\n}\n' % (engine, units))
COLUMN_POSE = lambda m: '{\n  "Shoulder": [%s]\n}\n' % m
engine = [
    Case('engine-not-object', 'json', RIG('"z-up"'), 2, '"z-up"', '"engine" must be an object like {"vectors": "column", "up": "z", "handedness": "left", "mayaUnitsPerEngineUnit": 100}', length=1, cmd='pose'),
    Case('engine-vectors', 'json', RIG('{"vectors": "columns"}'), 2, '"columns"', 'engine vectors must be "row" (p\' = p * M, Maya\'s) or "column" (p\' = M * p)', length=1, cmd='pose'),
    Case('engine-up', 'json', RIG('{"up": "Z"}'), 2, '"Z"', 'engine up must be "y" (Maya\'s) or "z"', length=1, cmd='pose'),
    Case('engine-handedness', 'json', RIG('{"up": "z", "handedness": 1}'), 2, '1', 'engine handedness must be "right" (Maya\'s) or "left"', length=1, cmd='pose'),
    Case('engine-unknown-field', 'json', RIG('{"forward": "-y"}'), 2, '"forward"', "unknown engine field 'forward' (known: vectors, up, handedness, mayaUnitsPerEngineUnit)", length=1, cmd='pose'),
    Case('engine-units-bad', 'json', RIG('{"mayaUnitsPerEngineUnit": 0}'), 2, '0', 'mayaUnitsPerEngineUnit must be a positive number in float32 range', length=1, cmd='pose'),
    Case('engine-units-twice', 'json', RIG('{"mayaUnitsPerEngineUnit": 100}', '\n  "units": {"mayaUnitsPerEngineUnit": 100},'), 2, '"mayaUnitsPerEngineUnit"', 'mayaUnitsPerEngineUnit is given in both "units" and "engine"; declare it once, in "engine"', cmd='pose', note="'mayaUnitsPerEngineUnit' is first given here"),
    Case('column-pose-translation-row', 'json', COLUMN_POSE('1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1'), 2, '[', "the matrix of 'Shoulder' is not affine: elements 12, 13, 14 must be 0 and element 15 must be 1 (column vectors: the translation is in 3, 7, 11)", length=1, cmd='pose %t/column.json --pose'),
    Case('column-pose-short', 'json', COLUMN_POSE('1, 0, 0, 0'), 2, '[', "the matrix of 'Shoulder' must be an array of 16 numbers (column vectors: row-major, translation in 3, 7, 11)", length=1, cmd='pose %t/column.json --pose'),
    Case('column-pose-units-overflow', 'json', COLUMN_POSE('1, 0, 0, 3e37, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1'), 2, '3e37', 'translation 3e37 does not fit in float32 in Maya units (times mayaUnitsPerEngineUnit 100)', length=1, cmd='pose %t/column.json --pose'),
]
write('engine.test', """
The engine convention of a rig description ("engine": vectors, up, handedness,
mayaUnitsPerEngineUnit) and the pose files of a column-vector engine, through rigc pose.""", engine,
      setup=""" && echo 'Pad.translateY = Shoulder.rotateZ;' > %t/pad.expr && echo '{"engine": {"vectors": "column", "mayaUnitsPerEngineUnit": 100}, "joints": [{"name": "Shoulder", "parent": null}], "animated": ["Shoulder"], "expressions": "pad.expr"}' > %t/column.json""")

ma = lambda body: '//Maya ASCII 2020 scene\n' + body
maya = [
    Case('ixp-not-string', 'ma', ma('createNode expression -n "e1";\n\tsetAttr ".ixp" 3;\n'), 3, '".ixp"', "expression 'e1': .ixp is not a string value", length=1),
    Case('maya-named-read', 'ma', ma('createNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" ".O[0] = B.ty;";\nconnectAttr "e1.out[0]" "A.tx";\n'), 3, 'B.ty', "plug 'B.ty' in the internal text of expression 'e1': .ixp reads inputs as .I[n]"),
    Case('maya-named-write', 'ma', ma('createNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" "A.tx = 1;";\n'), 3, 'A.tx', "plug 'A.tx' assigned in the internal text of expression 'e1': .ixp writes outputs as .O[n]"),
    # Maya refuses or renames a second node of one name; rigc names both lines.
    Case('maya-duplicate-node', 'ma', ma('createNode joint -n "J";\ncreateNode transform -n "K";\ncreateNode joint -n "J";\n'), 4, 'createNode', "a node named 'J' is created twice, at line 2 and line 4 (Maya renames or refuses the second)", length=1),
    # A statement that does not start with a command name: not a scene.
    Case('maya-not-a-statement', 'ma', ma('createNode joint -n "J";\n{ 3 + 4 };\n'), 3, '{', "expected a MEL command at the start of a statement, found '{': this is not a Maya ASCII scene", length=1),
    # Plug names are checked where the scene names them (rigc/PlugName.h): the byte, and a name
    # longer than 1024 bytes at its 1025th byte.
    Case('maya-bad-plug-byte', 'ma', ma('createNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" ".O[0] = .I[0];";\nconnectAttr "Driver-1.tx" "e1.in[0]";\nconnectAttr "e1.out[0]" "A.tx";\n'), 4, '-', "plug name 'Driver-1.tx' has byte 0x2D ('-') at offset 6; plug names are ASCII letters, digits and _ : | . [ ]"),
    Case('maya-long-plug', 'ma', ma('createNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" ".O[0] = 1;";\nconnectAttr "e1.out[0]" "' + 'N' * 1100 + '.tx";\n'), 4, 'N', "plug name '" + 'N' * 77 + "...' is 1103 bytes long; at most 1024 fit", nth=1024),
    Case('maya-bad-node-name', 'ma', ma('createNode expression -n "my expr";\n\tsetAttr ".ixp" -type "string" ".O[0] = 1;";\n'), 2, ' expr"', "plug name 'my expr.output[0]' has byte 0x20 at offset 2; plug names are ASCII letters, digits and _ : | . [ ]", length=1),
]
maya += [
    Case('maya-fan-out', 'ma', ma('createNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" ".O[0] = 1;";\nconnectAttr "e1.out[0]" "A.tx";\nconnectAttr "e1.out[0]" "C.tx";\n'), 2, 'createNode', "expression 'e1': .O[0] also drives 'C.translateX'; only its first destination 'A.translateX' is compiled", length=1, severity='warning', wflag='output-fanout'),
    Case('maya-no-ixp', 'ma', ma('createNode expression -n "e1";\ncreateNode expression -n "e2";\n\tsetAttr ".ixp" -type "string" ".O[0] = 1;";\nconnectAttr "e2.out[0]" "A.tx";\n'), 2, 'createNode', "expression node 'e1' has no .ixp text; skipped", length=1, severity='warning', wflag='empty-expression'),
]
write('maya.test', '''
Diagnostics of frontend/MayaAscii.cpp not already tested in test/maya (errors.test: MEL
command in .ixp, unknown function, unterminated string), with location and caret.''', maya)

# rigc character: the skeleton of a scene (frontend/MayaSkeleton.cpp).
HANDS = ('createNode joint -n "L";\ncreateNode joint -n "hand" -p "L";\ncreateNode joint -n "R";\n'
         'createNode joint -n "hand" -p "R";\ncreateNode expression -n "e1";\n'
         '\tsetAttr ".ixp" -type "string" ".O[0] = .I[0];";\n')
character = [
    Case('character-ambiguous-plug', 'ma', ma(HANDS + 'connectAttr "hand.tx" "e1.in[0]";\nconnectAttr "e1.out[0]" "L.ty";\n'), 8, '"hand.tx"', "plug 'hand.translateX': node 'hand' is ambiguous: it names '|L|hand' and '|R|hand'; spell its DAG path", length=1, cmd='character'),
    Case('character-rotate-order', 'ma', ma('createNode joint -n "J";\nsetAttr ".ro" 7;\n'), 3, '7', "rotateOrder must be 0..5 (xyz yzx zxy xzy yxz zyx)", cmd='character'),
    Case('character-pivot', 'ma', ma('createNode transform -n "g";\nsetAttr ".rp" -type "double3" 1 0 0 ;\ncreateNode joint -n "J" -p "g";\n'), 3, '".rp"', "transform '|g' sets rotatePivot; rigc composes a transform's translate, rotate, rotateAxis and scale, not its pivots or shear", cmd='character'),
    Case('character-not-a-transform', 'ma', ma('createNode ikHandle -n "h";\ncreateNode joint -n "J" -p "h";\n'), 2, '"h"', "'|h' (a node of type ikHandle) is above joint '|h|J'; a skeleton's DAG ancestors must be joints or transforms", length=1, cmd='character'),
    Case('character-not-a-number', 'ma', ma('createNode joint -n "J";\nsetAttr ".tx" abc;\ncreateNode joint -n "K" -p "J";\n'), 3, 'abc', 'expected a number finite in float32 for ".tx"', cmd='character'),
    Case('character-too-few-numbers', 'ma', ma('createNode joint -n "J";\nsetAttr ".t" -type "double3" 1 2;\n'), 3, '".t"', 'setAttr ".t" needs 3 numbers', cmd='character'),
    Case('character-unknown-unit', 'ma', ma('currentUnit -l parsec -a degree;\ncreateNode joint -n "J";\n'), 2, 'currentUnit', "unknown linear unit 'parsec' in currentUnit", length=1, cmd='character'),
    Case('character-reads-attribute', 'ma', ma('createNode joint -n "J";\naddAttr -ci true -sn "lift" -ln "lift" -at "double";\ncreateNode expression -n "e1";\nsetAttr ".ixp" -type "string" ".O[0] = .I[0];";\nconnectAttr "J.lift" "e1.in[0]";\nconnectAttr "e1.out[0]" "J.ty";\n'), 6, '"J.lift"', "the rig reads 'J.lift', an attribute of joint 'J' that is not one of its transform channels, and no expression writes it; a character's pose job gives the rig only its joints' translate, rotate and scale", length=1, cmd='character'),
    Case('character-reads-other-node', 'ma', ma('createNode joint -n "J";\ncreateNode expression -n "e1";\nsetAttr ".ixp" -type "string" ".O[0] = .I[0];";\nconnectAttr "ctrl.tx" "e1.in[0]";\nconnectAttr "e1.out[0]" "J.ty";\n'), 5, '"ctrl.tx"', "the rig reads 'ctrl.translateX', but 'ctrl' is not a joint of the scene's skeleton, and no expression writes it; a character's pose job gives the rig only its joints' translate, rotate and scale", length=1, cmd='character'),
    Case('character-joint-driven-elsewhere', 'ma', ma('createNode joint -n "a";\ncreateNode joint -n "h" -p "a";\ncreateNode poleVectorConstraint -n "pc1" -p "h";\nconnectAttr "pc1.ctx" "h.tx";\ncreateNode multDoubleLinear -n "m";\nconnectAttr "a.tx" "m.i1";\nconnectAttr "m.o" "h.ty";\n'), 5, 'h.tx', "joint 'h': 'h.tx' is driven by 'pc1.ctx' (poleVectorConstraint), which the compiled rig does not compute, so the character would hold its bind value; compile what drives it, or name 'h' in --animated if the engine's animation carries it", cmd='character'),
    Case('character-no-joint', 'ma', ma('createNode transform -n "g";\n'), 1, '//', "the scene has no joint: rigc character needs a skeleton (createNode joint)", length=1, cmd='character'),
]
write('character.test', """
Diagnostics of rigc character (frontend/MayaSkeleton.cpp): a plug whose node name is ambiguous
(with the candidates), channel values and units it cannot read (a joint below the bad one is
skipped, not read against a parent that is missing: a crash found by mutating the scenes of
test/character), a pivot on a transform, a node above a joint that is no transform, a scene
without joints, a plug the rig reads that no joint channel gives. No .rigc is written.""", character)

# frontend/MayaNetwork.cpp, MayaNodes.cpp: what rigc does not compile is named (issue 16 §4).
D = 'createNode joint -n "d";\n'
maya_nodes = [
    Case('node-unsupported-source', 'ma', ma(D + 'createNode ikHandle -n "ik1";\ncreateNode multiplyDivide -n "md";\nconnectAttr "ik1.ikb" "md.i1x";\nconnectAttr "md.ox" "h.tx";\n'), 5, 'ik1.ikb', "node 'ik1' (ikHandle) is not compiled by rigc; 'h.translateX' depends on it (--input='ik1.ikb' makes that plug an engine input)", length=1),
    Case('node-unsupported-expression-input', 'ma', ma(D + 'createNode poleVectorConstraint -n "pc1";\ncreateNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" ".O[0] = .I[0];";\nconnectAttr "pc1.ctx" "e1.in[0]";\nconnectAttr "e1.out[0]" "h.tx";\n'), 6, 'pc1.ctx', "node 'pc1' (poleVectorConstraint) is not compiled by rigc; expression 'e1' (writing 'h.translateX') reads it through 'pc1.ctx' (--input='pc1.ctx' makes that plug an engine input)", length=1),
    Case('node-refused', 'ma', ma(D + 'createNode remapValue -n "rv";\n\tsetAttr ".vl[0]" -type "float3" 0 0 4 ;\nconnectAttr "d.tx" "rv.i";\nconnectAttr "rv.ov" "h.tx";\n'), 3, 'createNode', "node 'rv' (remapValue) is not compiled: its ramp entry value[0] has interpolation 4, not 0..3 (None, Linear, Smooth, Spline); 'h.translateX' depends on it (--input='rv.outValue' makes that plug an engine input)", length=1),
    Case('node-color-ramp', 'ma', ma(D + 'createNode remapValue -n "rv";\nconnectAttr "d.tx" "rv.i";\nconnectAttr "rv.ocr" "h.tx";\n'), 3, 'createNode', "node 'rv' (remapValue) is not compiled: its color ramp (.outColorR) is not compiled; rigc compiles the value ramp; 'h.translateX' depends on it (--input='rv.outColorR' makes that plug an engine input)", length=1),
    Case('node-empty-ramp', 'ma', ma(D + 'createNode remapValue -n "rv";\nconnectAttr "d.tx" "rv.i";\nconnectAttr "rv.ov" "h.tx";\n'), 3, 'createNode', "node 'rv' (remapValue) is not compiled: its value ramp has no entry; 'h.translateX' depends on it (--input='rv.outValue' makes that plug an engine input)", length=1),
    Case('node-anim-curve', 'ma', ma(D + 'createNode animCurveUL -n "sdk1";\n\tsetAttr ".ktv[0]" 0 0;\n\tsetAttr ".kit[0]" 6;\nconnectAttr "d.tx" "sdk1.i";\nconnectAttr "sdk1.o" "h.tx";\n'), 5, '6', "rigc does not evaluate slow tangents (type 6)"),
    Case('node-anim-curve-unread', 'ma', ma(D + 'createNode animCurveUL -n "sdk1";\nconnectAttr "d.tx" "sdk1.i";\nconnectAttr "sdk1.o" "h.tx";\n'), 3, 'createNode', "node 'sdk1' (animCurveUL) is not compiled: its keys cannot be read (the error above); 'h.translateX' depends on it (--input='sdk1.output' makes that plug an engine input)", length=1),
    Case('node-unknown-output', 'ma', ma(D + 'createNode multiplyDivide -n "md";\nconnectAttr "md.foo" "h.tx";\n'), 3, 'createNode', "node 'md' (multiplyDivide) is not compiled: 'foo' is not an output of multiplyDivide rigc compiles; 'h.translateX' depends on it (--input='md.foo' makes that plug an engine input)", length=1),
    Case('node-state', 'ma', ma(D + 'createNode reverse -n "rev";\n\tsetAttr ".nds" 1;\nconnectAttr "d.tx" "rev.ix";\nconnectAttr "rev.ox" "h.tx";\n'), 3, 'createNode', "node 'rev' (reverse) is not compiled: its .nodeState is 1 (HasNoEffect or Blocking), not Normal; 'h.translateX' depends on it (--input='rev.outputX' makes that plug an engine input)", length=1),
    Case('node-operation-connected', 'ma', ma(D + 'createNode condition -n "c";\nconnectAttr "d.ty" "c.op";\nconnectAttr "c.ocr" "h.tx";\n'), 3, 'createNode', "node 'c' (condition) is not compiled: its .operation is connected; rigc compiles a constant operation; 'h.translateX' depends on it (--input='c.outColorR' makes that plug an engine input)", length=1),
    Case('node-operation-range', 'ma', ma(D + 'createNode multiplyDivide -n "md";\n\tsetAttr ".op" 7;\nconnectAttr "md.ox" "h.tx";\n'), 3, 'createNode', "node 'md' (multiplyDivide) is not compiled: its .operation is 7.000000, not one of 0..3; 'h.translateX' depends on it (--input='md.outputX' makes that plug an engine input)", length=1),
    Case('node-choice-missing', 'ma', ma(D + 'createNode choice -n "ch";\n\tsetAttr ".s" 4;\nconnectAttr "d.tx" "ch.i[0]";\nconnectAttr "ch.o" "h.tx";\n'), 3, 'createNode', "node 'ch' (choice) is not compiled: its .selector 4 selects no input; 'h.translateX' depends on it (--input='ch.output' makes that plug an engine input)", length=1),
    Case('node-cycle', 'ma', ma(D + 'createNode multiplyDivide -n "m1";\ncreateNode multiplyDivide -n "m2";\nconnectAttr "m2.ox" "m1.i1x";\nconnectAttr "m1.ox" "m2.i1x";\nconnectAttr "m1.ox" "h.tx";\n'), 3, 'createNode', "node 'm1' (multiplyDivide) is not compiled: its .outputX depends on itself (a dependency cycle); 'h.translateX' depends on it (--input='m1.outputX' makes that plug an engine input)", length=1),
    Case('node-ramp-connected', 'ma', ma(D + 'createNode remapValue -n "rv";\nconnectAttr "d.ty" "rv.vl[0].vp";\nconnectAttr "rv.ov" "h.tx";\n'), 3, 'createNode', "node 'rv' (remapValue) is not compiled: its ramp entry value[0] is connected; rigc compiles a constant ramp; 'h.translateX' depends on it (--input='rv.outValue' makes that plug an engine input)", length=1),
    Case('node-expression-attribute', 'ma', ma(D + 'createNode expression -n "e1";\n\tsetAttr ".ixp" -type "string" ".O[0] = 1;";\ncreateNode reverse -n "rev";\nconnectAttr "e1.tim" "rev.ix";\nconnectAttr "rev.ox" "h.tx";\n'), 6, 'e1.tim', "'e1.tim' is not an output rigc can read; 'h.translateX' depends on it (--input='e1.tim' makes that plug an engine input)", length=1),
    Case('node-empty-expression', 'ma', ma(D + 'createNode expression -n "e1";\ncreateNode reverse -n "rev";\nconnectAttr "e1.out[0]" "rev.ix";\nconnectAttr "rev.ox" "h.tx";\n'), 5, 'e1.out[0]', "expression 'e1' has no .ixp text, so it computes nothing; 'h.translateX' depends on it (--input='e1.output[0]' makes that plug an engine input)", length=1),
    Case('node-compound-mismatch', 'ma', ma(D + 'createNode multiplyDivide -n "md";\nconnectAttr "d.tx" "md.i1";\nconnectAttr "md.ox" "h.tx";\n'), 4, 'd.tx', "'d.tx' cannot feed 'md.i1': rigc connects a compound only to a compound of as many children", length=1),
    Case('node-compound-out-mismatch', 'ma', ma(D + 'createNode multiplyDivide -n "md";\nconnectAttr "md.o" "h.tx";\n'), 4, 'h.tx', "'md.o' cannot drive 'h.tx': rigc connects a compound only to a compound of as many children", length=1),
    # Constraint modes (frontend/MayaConstraints.cpp; docs/maya-nodes.md, "Constraint modes").
    Case('constraint-rest-off', 'ma', ma(D + 'createNode pointConstraint -n "pc";\n\taddAttr -ci true -k true -sn "w0" -ln "dW0" -dv 0 -min 0 -at "double";\nconnectAttr "d.t" "pc.tg[0].tt";\nconnectAttr "pc.w0" "pc.tg[0].tw";\nconnectAttr "pc.ctx" "h.tx";\n'), 3, 'createNode', "node 'pc' (pointConstraint) is not compiled: its target weights sum to 0 with its .enableRestPosition off, where what Maya shows is not documented (with it on, the rest position); 'h.translateX' depends on it (--input='pc.constraintTranslateX' makes that plug an engine input)", length=1),
    Case('constraint-rest-connected', 'ma', ma(D + 'createNode pointConstraint -n "pc";\nconnectAttr "d.v" "pc.erp";\nconnectAttr "d.t" "pc.tg[0].tt";\nconnectAttr "pc.ctx" "h.tx";\n'), 3, 'createNode', "node 'pc' (pointConstraint) is not compiled: its .enableRestPosition is connected; rigc compiles a constant enableRestPosition; 'h.translateX' depends on it (--input='pc.constraintTranslateX' makes that plug an engine input)", length=1),
    Case('constraint-scene-up-unread', 'ma', ma(D + 'createNode script -n "upAxisScriptNode";\n\tsetAttr ".b" -type "string" "upAxis -q -ax";\ncreateNode aimConstraint -n "ac";\n\tsetAttr ".wut" 0;\nconnectAttr "d.t" "ac.tg[0].tt";\nconnectAttr "ac.crx" "h.rx";\n'), 5, 'createNode', "node 'ac' (aimConstraint) is not compiled: its .worldUpType is 0 (scene), and the scene's upAxisScriptNode runs neither upAxis -ax \"y\" nor upAxis -ax \"z\", which is where rigc reads the scene's up axis; 'h.rotateX' depends on it (--input='ac.constraintRotateX' makes that plug an engine input)", length=1),
]
write('maya-nodes.test', """
Diagnostics of frontend/MayaNetwork.cpp and MayaNodes.cpp: a node rigc does not compile,
or a utility node whose lowering refuses, named with the plugs that depend on it.""", maya_nodes)
