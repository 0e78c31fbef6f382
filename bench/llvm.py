"""Diagnostics read from numba's optimised LLVM IR: whether the RK4 loop calls the rhs out of
line and how many NRT reference-count calls sit in the rhs and the loop (kernel part), and
the NRT_incref/NRT_decref call sites in the time loop of the ensemble's block kernel
(ensemble part). Bench copies are compiled afresh: code loaded from numba's disk cache
carries no IR.
"""

import re
from collections import Counter

import numpy as np

from common import BOUND, NOISE
import gearmodel as gm
from gearmodel.model.ensemble import sweeps as gm_ensemble
from gearmodel.model import layout as L

import variants as V


# ---------------------------------------------------------------------------------------
# the RK4 loop
def demangle(symbol):
    """Returns the dotted path an Itanium-mangled numba symbol (_ZN...) encodes, e.g.
    'gearmodel.model.gear.gear_rhs'."""
    parts, s = [], symbol[3:]
    while s and s[0].isdigit():
        k = re.match(r"\d+", s).group(0)
        parts.append(s[len(k):len(k) + int(k)])
        s = s[len(k) + int(k):]
    return ".".join(parts)


def mangle(dotted):
    """Returns the symbol prefix numba gives the function of a dotted path (the inverse of
    demangle), e.g. '_ZN9gearmodel5model8ensemble15_section_blocks'."""
    return "_ZN" + "".join(f"{len(p)}{p}" for p in dotted.split("."))


def llvm_functions(dispatcher):
    """Returns {demangled-prefix: (symbol, body)} of the optimised LLVM module of
    dispatcher's last compiled signature (prefix = the dotted path encoded after _ZN, e.g.
    'gearmodel.model.gear.gear_rhs')."""
    ll = dispatcher.inspect_llvm(dispatcher.signatures[-1])
    funcs = {}
    for chunk in ll.split("\ndefine ")[1:]:
        m = re.search(r"@(_ZN[0-9A-Za-z_]+)\(", chunk.split("\n", 1)[0])
        if not m:
            continue
        funcs[demangle(m.group(1))] = (m.group(1), chunk[:chunk.find("\n}\n")])
    return funcs


def call_counts(body, names):
    pat = r"call [^@\n]*@(" + "|".join(re.escape(n) for n in names) + r")\("
    return Counter(re.findall(pat, body))


def kernel_diagnostics():
    """Inspects the compiled loops: is gear_rhs called out of line, and how many NRT
    reference-count calls sit in the rhs and in the loop. Returns rows (variant key, rhs
    call sites in the loop, "incref/decref" in the rhs, "incref/decref" in the loop)."""
    rows = []
    # the kernels' names carry a suffix naming their right-hand side (_specialise)
    specs = [("base", V.shipped_uncached.advance, "gearmodel.dynamics._rk4._advance__",
              "gear_rhs"),
             ("rhs_other", V.advance_other, "gearmodel.dynamics._rk4._advance__",
              V.RHS_OTHER_NAME)]
    p = gm.GearParams.paper().pack(1.5)
    for kind, disp, loop_name, rhs_name in specs:
        disp(gm.PAPER_X0.copy(), p, 0.0, 0.01, 0, 1, NOISE, L.NOISE0, BOUND,
             np.empty((5, 10)))    # compile (these copies are never cached)
        funcs = llvm_functions(disp)
        loop = next((v for k, v in funcs.items() if k.startswith(loop_name)), None)
        rhs = next((v for k, v in funcs.items()
                    if k.rsplit(".", 1)[-1].startswith(rhs_name + "__")), None)
        if loop is None:
            rows.append((kind, "n/a", "n/a", "n/a"))
            continue
        names = ["NRT_incref", "NRT_decref"] + ([rhs[0]] if rhs else [])
        cl = call_counts(loop[1], names)
        cr = call_counts(rhs[1], ["NRT_incref", "NRT_decref"]) if rhs else Counter()
        rows.append((kind, cl.get(rhs[0], 0) if rhs else 0,
                     f"{cr['NRT_incref']}/{cr['NRT_decref']}",
                     f"{cl['NRT_incref']}/{cl['NRT_decref']}"))
    return rows


# ---------------------------------------------------------------------------------------
# the time loop of the ensemble's block kernel
def basic_blocks(body):
    """Returns ({label: lines}, {label: successor labels}) of an LLVM function body."""
    blocks, cur = {"entry": []}, "entry"
    for ln in body.splitlines()[1:]:
        lab = re.match(r'^"?([\w.\-]+)"?:', ln)
        if lab:
            cur = lab.group(1)
            blocks[cur] = []
        else:
            blocks[cur].append(ln)
    succ = {b: [x.strip('"') for ln in lines
                if re.match(r"\s*(br|switch|indirectbr|invoke)\b", ln)
                for x in re.findall(r'label %("?[\w.\-]+"?)', ln)]
            for b, lines in blocks.items()}
    return blocks, succ


def strongly_connected(nodes, succ):
    """Returns the strongly connected components of the graph (Tarjan, iterative)."""
    index, low, on, stack, sccs, counter = {}, {}, set(), [], [], [0]
    for root in nodes:
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            v, i = work.pop()
            if i == 0:
                index[v] = low[v] = counter[0]
                counter[0] += 1
                stack.append(v)
                on.add(v)
            nxt = succ.get(v, [])
            if i < len(nxt):
                work.append((v, i + 1))
                w = nxt[i]
                if w not in index:
                    work.append((w, 0))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                sccs.append(comp)
            if work:
                u = work[-1][0]
                low[u] = min(low[u], low[v])
    return sccs


def loop_refops(ll, prefix):
    """Returns (NRT_incref, NRT_decref call sites, NRT_incref calls in the loop header,
    blocks) in the largest cycle (the time loop) of the function of LLVM module text `ll`
    whose name starts with `prefix`, or None if there is no such function."""
    for chunk in ll.split("\ndefine ")[1:]:
        m = re.search(r"@\"?([^\"(]+)\"?\(", chunk.split("\n", 1)[0])
        if not m or not m.group(1).startswith(prefix):
            continue
        blocks, succ = basic_blocks(chunk[:chunk.find("\n}\n")])
        big = max(strongly_connected(blocks, succ), key=len)
        inside = set(big)
        text = "\n".join(ln for b in big for ln in blocks[b])
        c = Counter(re.findall(r"call [^@\n]*@(NRT_incref|NRT_decref)\(", text))
        # the loop header: the block of the cycle entered from outside it (runs every step)
        heads = [b for b in big if any(b in succ[a] for a in blocks if a not in inside)]
        head = Counter(re.findall(r"call [^@\n]*@(NRT_incref)\(",
                                  "\n".join(ln for b in heads for ln in blocks[b])))
        return c["NRT_incref"], c["NRT_decref"], head["NRT_incref"], len(big)
    return None


#: symbol prefix of the ensemble's block kernel (named after the module it lives in)
BLOCK_KERNEL = mangle(gm_ensemble.__name__ + "._section_blocks")


def ensemble_diagnostics(variant):
    """Refcount calls in the time loop of the block kernel: a copy with gearmodel's
    options (the shipped code is cached, numba does not show its IR) and the variant."""
    params = gm.GearParams.paper()
    copy = V.EnsembleVariant()
    rows = []
    for label, v in (("numba ensemble `_section_blocks` (copy with gearmodel's options, "
                       "`_nrt=False`)", copy), ("numba variant `_nrt=True`", variant)):
        rows.append((label, loop_refops(v.block_llvm(params), BLOCK_KERNEL)))
    return rows
