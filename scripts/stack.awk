# Worst-case stack depth, in bytes, of the call tree under a function of a linked Thumb
# binary, from its disassembly (`llvm-objdump -d --no-show-raw-insn` or GNU objdump with the
# same flag, mangled names): `awk -v root=SUBSTRING -f scripts/stack.awk DISASSEMBLY`, the
# deepest of the functions whose names contain SUBSTRING.
#
# A function's frame is what its prologue reserves: `push`/`vpush` (4 bytes per core
# register, 8 per double, 4 per single register) and `sub sp, #n`. The depth of a function
# is its frame plus the deepest of its callees (`bl`/`blx` to another function; a `b` to
# another function, a tail call, is counted as a call, which can only overestimate). A call
# through a register (`blx rN`, as code optimised for size emits) is taken to go to any of the
# functions whose addresses the calling function loads from its literal pool: the engine passes
# no function pointers, so that is where such an address comes from. The exception entry the
# core itself pushes is not included. Prints the depth and the deepest path; "unbounded" and
# exit status 1 on recursion or on a call through a register with no such address.
#
# `-v external=REGEX`: functions (mangled names) whose calls through a register leave the
# binary (the RP2040's float and memory routines in its boot ROM, which cannot reach Rust's
# panic machinery); their callees are not counted (the stack bound then excludes the ROM's).
#
# With `-v reach=1` it prints instead every function the matching functions can reach, one
# mangled name per line (themselves included): `| grep panicking` tells whether a control
# step can panic in a binary that links a panic handler for other code.

function regs(list, n, parts, i, r, lohi) {
  # "{r4, r5, lr}" or "{d8-d9}" -> register count
  gsub(/[{} ]/, "", list)
  n = 0
  split(list, parts, ",")
  for (i in parts) {
    r = parts[i]
    if (r ~ /-/) {
      split(r, lohi, "-")
      gsub(/[a-z]/, "", lohi[1])
      gsub(/[a-z]/, "", lohi[2])
      n += lohi[2] - lohi[1] + 1
    } else if (r != "") {
      n++
    }
  }
  return n
}

# A hexadecimal string (with or without 0x) as a number (mawk has no strtonum).
function hex(h, i, v) {
  sub(/^0x/, "", h)
  h = tolower(h)
  v = 0
  for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1
  return v
}

function add_call(f, t) {
  if (!((f, t) in seen)) {
    seen[f, t] = 1
    calls[f, ++ncalls[f]] = t
  }
}

# Marks f and everything it calls as reached.
function visit(f, i) {
  if (f in reached) return
  reached[f] = 1
  for (i = 1; i <= ncalls[f]; i++) visit(calls[f, i])
}

# The depth of f (memoised), with the path in `via`.
function depth(f, i, c, d, best, next_f) {
  if (f in memo) return memo[f]
  if (f in active) {
    print "stack.awk: recursion through " f > "/dev/stderr"
    failed = 1
    return 0
  }
  active[f] = 1
  best = 0
  next_f = ""
  for (i = 1; i <= ncalls[f]; i++) {
    c = calls[f, i]
    d = depth(c)
    if (d > best) {
      best = d
      next_f = c
    }
  }
  delete active[f]
  via[f] = next_f
  memo[f] = frame[f] + best
  return memo[f]
}

/^[0-9a-f]+ <[^>]+>:$/ {
  name = $2
  sub(/^</, "", name)
  sub(/>:$/, "", name)
  if (name ~ /^\$/) next
  cur = name
  frame[cur] += 0
  ncalls[cur] += 0
  at[hex($1)] = cur
  next
}

# Literal-pool data: remember every word by its address.
cur != "" && /\.word/ {
  a = $1
  sub(/:$/, "", a)
  w = $0
  sub(/.*\.word[ \t]+/, "", w)
  sub(/[ \t].*/, "", w)
  word[hex(a)] = hex(w)
  next
}

cur != "" && /^ *[0-9a-f]+:/ {
  # Fields: address, mnemonic, operands...
  op = $2
  rest = $0
  sub(/^ *[0-9a-f]+:[ \t]+[^ \t]+[ \t]*/, "", rest)
  if (op == "push" || op == "push.w" || op == "stmdb") {
    frame[cur] += 4 * regs(substr(rest, index(rest, "{"), index(rest, "}") - index(rest, "{") + 1))
  } else if (op == "vpush" || op == "vpush.64" || op == "vpush.32") {
    list = substr(rest, index(rest, "{"), index(rest, "}") - index(rest, "{") + 1)
    frame[cur] += (list ~ /d[0-9]/ ? 8 : 4) * regs(list)
  } else if ((op == "sub" || op == "sub.w" || op == "subw") && rest ~ /^sp, (sp, )?#/) {
    n = rest
    sub(/.*#/, "", n)
    sub(/[^0-9].*/, "", n)
    frame[cur] += n + 0
  } else if (op == "ldr" && rest ~ /\[pc, #[0-9]+\]/ && rest ~ /@/) {
    # ldr rN, [pc, #k] @ 0xADDR (LLVM) or @ (ADDR <...>) (GNU): a literal-pool load.
    a = rest
    sub(/.*@[ \t(]*/, "", a)
    sub(/[^0-9a-fx].*/, "", a)
    pool[cur, ++npool[cur]] = hex(a)
  } else if (op == "blx" && rest ~ /^(r[0-9]|lr|ip)/) {
    by_register[cur] = $0
  } else if (op ~ /^(bl|blx|b|b\.w)$/ && rest ~ /</) {
    t = rest
    sub(/.*</, "", t)
    sub(/>.*/, "", t)
    # A branch within the function (or to a local label) is not a call.
    sub(/\+0x[0-9a-f]+$/, "", t)
    if (t ~ /^\$/ || t == cur) next
    add_call(cur, t)
  }
}

END {
  for (f in by_register) {
    found = 0
    for (i = 1; i <= npool[f]; i++) {
      v = word[pool[f, i]]
      # A Thumb function's address has bit 0 set.
      if (v % 2 == 1 && ((v - 1) in at)) {
        add_call(f, at[v - 1])
        found = 1
      }
    }
    if (!found) unresolved[f] = 1
  }
  # What the matching functions reach; an unresolved call through a register matters there
  # only (formatting code elsewhere in a binary has them).
  n = 0
  for (f in frame) if (index(f, root)) { visit(f); n++ }
  if (n == 0) {
    print "stack.awk: no function matches " root > "/dev/stderr"
    exit 1
  }
  for (f in reached) {
    if (reach) print f
    if ((f in unresolved) && !(external != "" && f ~ external)) {
      print "stack.awk: a call through a register in " f " to no function it loads: " by_register[f] > "/dev/stderr"
      failed = 1
    }
  }
  if (reach) exit failed
  # Several functions may match (instances of a generic function): the deepest of them.
  total = -1
  for (f in frame) {
    if (index(f, root)) {
      d = depth(f)
      if (d > total) {
        total = d
        r = f
      }
    }
  }
  if (total < 0) {
    print "stack.awk: no function matches " root > "/dev/stderr"
    exit 1
  }
  if (failed) {
    print "unbounded"
    exit 1
  }
  path = ""
  for (f = r; f != ""; f = via[f]) path = path (path == "" ? "" : " > ") f " (" frame[f] ")"
  print total, path
}
