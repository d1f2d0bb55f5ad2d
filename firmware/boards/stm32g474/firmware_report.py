#!/usr/bin/python3
"""Size and worst-case stack report of a Cortex-M firmware image.

Size: arm-none-eabi-size -A sections summed into flash (text, rodata,
vectors, init arrays, .data's load image) and RAM (.data, .bss, .stack).
Stack: every object compiled with -fcallgraph-info=su leaves a .ci file
(GCC's VCG call graph with each function's frame); the worst case is the
deepest path from each root (reset, each interrupt), plus the interrupts
stacked on top of the main path (each preempts at most once: distinct
priorities), plus the largest leaf the graph does not see: a libgcc helper
or one of the board's assembly kernels (measured from the image's
prologues). Calls the graph cannot resolve (indirect) are listed; the bound
then holds only if they stay within the listed functions or those leaves.
"""
import argparse
import glob
import os
import re
import subprocess
import sys


def sizes(size_tool, elf):
    out = subprocess.run([size_tool, "-A", elf], capture_output=True, text=True, check=True).stdout
    sec = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[1].isdigit():
            sec[parts[0]] = (int(parts[1]), int(parts[2]))
    flash = sum(s for name, (s, a) in sec.items() if name in (".isr_vector", ".text", ".ARM.exidx", ".ARM.extab", ".init_array", ".data"))
    ram = sum(s for name, (s, a) in sec.items() if name in (".data", ".bss", ".stack"))
    return flash, ram, sec


def bare(name):
    # "path/file.cpp:_Z..." (a TU-local node) and "_Z..." (a call to another TU): one key.
    return re.sub(r"^.*:", "", name)


def callgraph(objects_dir, indirect_targets):
    frames, edges, dynamic = {}, {}, set()
    files = glob.glob(os.path.join(objects_dir, "**", "*.ci"), recursive=True)
    node_re = re.compile(r'node:\s*\{\s*title:\s*"([^"]+)"\s*label:\s*"([^"]*)"')
    edge_re = re.compile(r'edge:\s*\{\s*sourcename:\s*"([^"]+)"\s*targetname:\s*"([^"]+)"')
    for path in files:
        text = open(path).read()
        for title, label in node_re.findall(text):
            title = bare(title)
            m = re.search(r"(\d+) bytes \((static|dynamic|dynamic,bounded)\)", label.replace("\\n", "\n"))
            if m:
                frames[title] = max(frames.get(title, 0), int(m.group(1)))
                if m.group(2) == "dynamic":
                    dynamic.add(title)
            else:
                frames.setdefault(title, 0)
        for src, dst in edge_re.findall(text):
            edges.setdefault(bare(src), set()).add(bare(dst))
    # Indirect calls: the function pointers this image passes around.
    targets = {n for n in frames if any(t in n for t in indirect_targets)}
    indirect_sites = sorted(n for n, d in edges.items() if "__indirect_call" in d)
    for n in indirect_sites:
        edges[n].discard("__indirect_call")
        edges[n] |= targets
    # A complete-object constructor (C1) is an alias of the base one (C2).
    for n in list(frames):
        if "C2E" in n:
            alias = n.replace("C2E", "C1E", 1)
            frames.setdefault(alias, frames[n])
            edges.setdefault(alias, set()).update(edges.get(n, ()))
    external = sorted({d for ds in edges.values() for d in ds if d not in frames})
    return frames, edges, dynamic, len(files), indirect_sites, sorted(targets), external


def assembly_leaf_frames(objdump, elf):
    """Stack bytes of the board's assembly kernels (extern "C" vlp_*): leaves
    that GCC's call graph only names. Every stack-growing instruction in the
    function's text counts once (push, stmdb sp!, vpush, sub sp)."""
    out = subprocess.run([objdump, "-d", elf], capture_output=True, text=True, check=True).stdout
    frames, name = {}, None
    for line in out.splitlines():
        m = re.match(r"^[0-9a-f]+ <(vlp_\w+)>:$", line)
        if m:
            name = m.group(1)
            frames[name] = 0
            continue
        if re.match(r"^[0-9a-f]+ <", line):
            name = None
        if name is None:
            continue
        m = re.search(r"\t(push(?:\.w)?|stmdb(?:\.w)?\s+sp!,|vpush)\s*\{([^}]*)\}", line)
        if m:
            regs = 0
            for part in m.group(2).split(","):
                part = part.strip()
                r = re.match(r"([rsd])(\d+)-[rsd](\d+)$", part)
                width = 8 if part.startswith("d") else 4
                regs += (int(r.group(3)) - int(r.group(2)) + 1) * width if r else width
            frames[name] += regs
            continue
        m = re.search(r"\tsub(?:\.w)?\s+sp,\s*(?:sp,\s*)?#(\d+)", line)
        if m:
            frames[name] += int(m.group(1))
    return frames


def worst(root, frames, edges, names, memo, stack):
    if root in memo:
        return memo[root]
    if root in stack:
        return (0, [root + " (recursion!)"])
    stack.add(root)
    best = (0, [])
    for callee in edges.get(root, ()):
        best = max(best, worst(callee, frames, edges, names, memo, stack), key=lambda t: t[0])
    stack.discard(root)
    result = (frames.get(root, 0) + best[0], [root] + best[1])
    memo[root] = result
    return result


def find_node(frames, edges, symbol):
    for title in list(frames) + list(edges):
        if title == symbol or title.endswith(":" + symbol):
            return title
    return None


def Demangle(name):
    r = subprocess.run(["c++filt", name], capture_output=True, text=True)
    text = r.stdout.strip() if r.returncode == 0 else name
    return re.sub(r"\(.*", "", text)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--elf", required=True)
    p.add_argument("--map", required=True)
    p.add_argument("--size", required=True)
    p.add_argument("--objects", required=True)
    p.add_argument("--flash-bytes", type=int, required=True)
    p.add_argument("--ram-bytes", type=int, required=True)
    p.add_argument("--stack-bytes", type=int, required=True)
    p.add_argument("--roots", nargs="+", required=True, help="first: the main path's root")
    p.add_argument("--indirect-targets", nargs="*", default=[],
                   help="substrings of the functions an indirect call may reach")
    p.add_argument("--out")
    p.add_argument("--check", action="store_true")
    a = p.parse_args()

    flash, ram, sec = sizes(a.size, a.elf)
    frames, edges, dynamic, nfiles, indirect_sites, targets, external = callgraph(a.objects, a.indirect_targets)
    lines = ["image: %s" % a.elf,
             "flash: %d of %d bytes (%.1f %%)" % (flash, a.flash_bytes, 100.0 * flash / a.flash_bytes),
             "ram:   %d of %d bytes (%.1f %%), of which stack %d" % (ram, a.ram_bytes, 100.0 * ram / a.ram_bytes, a.stack_bytes)]
    for name in (".isr_vector", ".text", ".data", ".bss", ".stack"):
        if name in sec:
            lines.append("  %-12s %8d bytes at 0x%08x" % (name, sec[name][0], sec[name][1]))
    lines.append("stack (from %d call-graph files, %d functions):" % (nfiles, len(frames)))
    memo = {}
    per_root = {}
    for root in a.roots:
        node = find_node(frames, edges, root)
        if node is None:
            lines.append("  %-28s not in the call graph" % root)
            continue
        depth, path = worst(node, frames, edges, None, memo, set())
        per_root[root] = depth
        shown = " > ".join(Demangle(n)[:50] for n in path[:6])
        lines.append("  %-28s %6d bytes  %s%s" % (root, depth, shown, " > ..." if len(path) > 6 else ""))
    main_root = a.roots[0]
    # Exception entry stacks 8 words (26 with the FPU context) per level.
    exception_frame = 26 * 4
    interrupts = [d + exception_frame for r, d in per_root.items() if r != main_root and r != "DefaultHandler"]
    # Leaves outside GCC's call graph: libgcc's soft-float/64-bit division
    # helpers (called implicitly; at most a few words) and the board's
    # assembly kernels (measured from the image). One leaf at a time sits on
    # top of the deepest path.
    assembly = assembly_leaf_frames(a.size.replace("-size", "-objdump"), a.elf)
    deepest_asm = max(assembly.items(), key=lambda kv: kv[1]) if assembly else ("none", 0)
    library_leaf = max(64, deepest_asm[1])
    total = per_root.get(main_root, 0) + library_leaf + sum(interrupts)
    lines.append("  leaves: libgcc <= 64 bytes; %d assembly kernels <= %d bytes (%s)"
                 % (len(assembly), deepest_asm[1], deepest_asm[0]))
    lines.append("  worst case: main path %d + leaf %d + interrupts (each + %d-byte FP exception frame) %s = %d bytes (budget %d)"
                 % (per_root.get(main_root, 0), library_leaf, exception_frame,
                    "+".join(str(i) for i in interrupts) or "0", total, a.stack_bytes))
    if indirect_sites:
        lines.append("  %d functions call through pointers; assumed targets: %s"
                     % (len(indirect_sites), ", ".join(targets) or "none"))
    if external:
        lines.append("  not compiled with -fstack-usage (libc/libgcc, counted as 0): " + ", ".join(external))
    if dynamic:
        lines.append("  dynamic frames: " + ", ".join(sorted(re.sub(r"^.*:", "", n) for n in dynamic)))
    report = "\n".join(lines) + "\n"
    if a.out:
        open(a.out, "w").write(report)
    print(report, end="")
    if a.check:
        bad = []
        if flash > a.flash_bytes: bad.append("flash overflow")
        if ram > a.ram_bytes: bad.append("ram overflow")
        if main_root not in per_root: bad.append("no call graph for " + main_root)
        if total > a.stack_bytes: bad.append("stack bound %d > %d" % (total, a.stack_bytes))
        if dynamic: bad.append("unbounded dynamic stack frames")
        if bad:
            sys.exit("FAIL: " + "; ".join(bad))
        print("PASS")


if __name__ == "__main__":
    main()
