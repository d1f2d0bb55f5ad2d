"""The Cortex-M4F core of the virtual board: unicorn (Debian's python3-unicorn,
QEMU's Thumb-2 + FPv4 translator) runs the image; this module adds what
unicorn lacks on M-profile: the NVIC (enable / pending / priority registers),
SysTick, DWT CYCCNT, exception entry (8-word frame, or 26 words with the FP
context when CONTROL.FPCA is set, the 8-byte alignment of the frame, EXC_RETURN
in LR) and exception return, and WFI sleep.

Time: the virtual clock counts executed instructions at SYSCLK, one cycle each
(not the flash wait states, LDM/STM beats or the 12-cycle exception entry the
real core adds). Unicorn runs in slices of `emu_start(count=N)`; a slice ends
at the next peripheral event the board schedules (a DMA half-block, a UART
byte, the watchdog), so events arrive at their exact instruction; what code
itself makes pending (a write enabling a pending interrupt, CPSIE) is taken
at the end of the slice it happens in (at most MAX_SLICE instructions later).
FP lazy stacking: the core reserves the FP part of the frame and fills it only
if the handler uses the FPU; this model fills it at entry and restores it at
return, which leaves the same registers behind.
"""
import ctypes
import re
import struct
import subprocess

from unicorn import (UC_ARCH_ARM, UC_HOOK_CODE, UC_HOOK_INTR, UC_HOOK_MEM_INVALID, UC_MODE_MCLASS,
                     UC_MODE_THUMB, UC_PROT_ALL, Uc, UcError)
from unicorn.arm_const import *  # noqa: F401,F403 (register ids)
from unicorn import arm_const

MAX_SLICE = 2000
EXCP_EXCEPTION_EXIT = 8   # QEMU's exception number for a branch to 0xFFFFFFxx
EXCP_BKPT = 7
IDLE_LOOP = 0x70000000    # harness page (FMC bank 3, unused on this board): WFI sleeps here,
IDLE_BYTES = 0x2000       # a sled of NOPs longer than a slice: the PC tells the idle instructions
STALL_LOOP = IDLE_LOOP + IDLE_BYTES  # `b .`: a hung main loop (the watchdog test)
FLASH, FLASH_SIZE = 0x08000000, 512 * 1024
SRAM, SRAM_SIZE = 0x20000000, 96 * 1024     # SRAM1 + SRAM2
CCM, CCM_SIZE = 0x10000000, 32 * 1024       # CCM SRAM, also at 0x20018000
NUM_IRQS = 102


class Fault(Exception):
    """The image did something the virtual board rejects (names the PC)."""


R = arm_const
GPR = [R.UC_ARM_REG_R0, R.UC_ARM_REG_R1, R.UC_ARM_REG_R2, R.UC_ARM_REG_R3, R.UC_ARM_REG_R12, R.UC_ARM_REG_LR]
SREG = [getattr(R, "UC_ARM_REG_S%d" % i) for i in range(16)]


def load_elf(path):
    """PT_LOAD segments of a 32-bit little-endian ELF: (physical address, bytes)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x7fELF" or data[4] != 1 or data[5] != 1:
        raise Fault("%s: not a 32-bit little-endian ELF" % path)
    phoff, = struct.unpack_from("<I", data, 28)
    phentsize, phnum = struct.unpack_from("<HH", data, 42)
    out = []
    for i in range(phnum):
        p_type, p_offset, _vaddr, p_paddr, p_filesz, _memsz, _flags, _align = struct.unpack_from(
            "<8I", data, phoff + i * phentsize)
        if p_type == 1 and p_filesz:
            out.append((p_paddr, data[p_offset:p_offset + p_filesz]))
    return data, out


def find_wfi(image_bytes, base):
    """Addresses of WFI (0xBF30) right after DSB SY, the firmware's only use."""
    out = []
    pattern = bytes.fromhex("bff34f8f30bf")
    i = image_bytes.find(pattern)
    while i >= 0:
        out.append(base + i + 4)
        i = image_bytes.find(pattern, i + 2)
    return out


def it_block_states(elf_path, objdump="arm-none-eabi-objdump"):
    """ITSTATE at each instruction inside an IT block (address -> the 8-bit
    IT field). Unicorn 2.0.1 loses the IT state when a slice stops inside an
    IT block (unicorn issue #853): the harness writes it back into XPSR before
    resuming there, and takes no exception there."""
    out = subprocess.run([objdump, "-d", elf_path], capture_output=True, text=True, check=True).stdout
    states = {}
    pending = state = 0
    for line in out.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\t([0-9a-f]+) ?[0-9a-f]*\s*\t(\S+)", line)
        if not m:
            continue
        addr, op = int(m.group(1), 16), m.group(3)
        if pending:
            states[addr] = state
            # ITAdvance (ARMv7-M A7.3.2): the mask shifts until it is empty.
            state = 0 if state & 7 == 0 else (state & 0xE0) | ((state << 1) & 0x1F)
            pending -= 1
        if re.fullmatch(r"it[te]{0,3}", op):
            pending = len(op) - 1
            state = int(m.group(2), 16) & 0xFF
    return states


class Core:
    def __init__(self, elf_path):
        self.uc = Uc(UC_ARCH_ARM, UC_MODE_THUMB | UC_MODE_MCLASS)
        self.uc.ctl_set_cpu_model(R.UC_CPU_ARM_CORTEX_M4)
        self.cycles = 0            # the virtual clock, in SYSCLK cycles (= instructions)
        self.fault = None
        self.board = None
        self.pending = set()       # exception numbers (16 + IRQ for lines)
        self.enabled = set()       # IRQ lines enabled in the NVIC
        self.prio = bytearray(NUM_IRQS)  # NVIC_IPR
        self.shpr = bytearray(12)        # SHPR1..3: priorities of exceptions 4..15
        self.active = []           # stack of active exception numbers
        self.sleeping = False
        self.wfi_resume = 0
        self.scs = {}              # SCS words kept as memory
        self.scs.update({0xE000ED00: 0x410FC241, 0xE000ED14: 0x200, 0xE000EF34: 0xC0000000})
        self.systick = {"ctrl": 0, "load": 0, "val": 0, "next": None}
        self.dwt_ctrl = 0
        self.cyccnt_base = 0
        self.reset_requested = False
        self.idle_cycles = 0       # cycles asleep in WFI
        self.masked_steps = 0
        self.stalled_at = None
        self.slice_end = 0         # an access in a slice happened in [cycles, slice_end]
        self.awake_since = None
        self.longest_awake = 0
        self._map_memory()
        image, segments = load_elf(elf_path)
        for addr, blob in segments:
            if not FLASH <= addr < FLASH + FLASH_SIZE or addr + len(blob) > FLASH + FLASH_SIZE:
                raise Fault("%s: segment at 0x%08X is outside the flash" % (elf_path, addr))
            self.uc.mem_write(addr, blob)
        flash = bytes(self.uc.mem_read(FLASH, max(a + len(b) for a, b in segments) - FLASH))
        self.sp0, self.pc0 = struct.unpack_from("<II", flash, 0)
        for addr in find_wfi(flash, FLASH):
            self.uc.hook_add(UC_HOOK_CODE, self._on_wfi, begin=addr, end=addr)
        self.uc.hook_add(UC_HOOK_INTR, self._on_exception)
        self.uc.hook_add(UC_HOOK_MEM_INVALID, self._on_invalid)
        self.uc.reg_write(R.UC_ARM_REG_MSP, self.sp0)
        self.uc.reg_write(R.UC_ARM_REG_SP, self.sp0)
        self.pc = self.pc0 & ~1
        self.it_states = it_block_states(elf_path)

    # -- memory -------------------------------------------------------------
    def _map_memory(self):
        uc = self.uc
        uc.mem_map(FLASH, FLASH_SIZE, UC_PROT_ALL)
        self._sram = ctypes.create_string_buffer(SRAM_SIZE + CCM_SIZE)
        base = ctypes.addressof(self._sram)
        uc.mem_map_ptr(SRAM, SRAM_SIZE + CCM_SIZE, UC_PROT_ALL, base)         # CCM alias at 0x20018000
        uc.mem_map_ptr(CCM, CCM_SIZE, UC_PROT_ALL, base + SRAM_SIZE)
        uc.mem_map(IDLE_LOOP, IDLE_BYTES + 0x1000, UC_PROT_ALL)
        uc.mem_write(IDLE_LOOP, b"\x00\xbf" * (IDLE_BYTES // 2 - 1) + b"\xfe\xe7" * 0x801)  # nop ...; b .
        uc.mmio_map(0xE000E000, 0x1000, self._scs_read, None, self._scs_write, None)
        uc.mmio_map(0xE0001000, 0x1000, self._dwt_read, None, self._dwt_write, None)

    def fail(self, message):
        if self.fault is None:
            self.fault = "PC 0x%08X: %s" % (self.uc.reg_read(R.UC_ARM_REG_PC), message)
        self.uc.emu_stop()

    def _on_invalid(self, uc, access, address, size, value, _):
        self.fail("%d-byte access to unmapped 0x%08X (no memory or peripheral there)" % (size, address))
        return False

    # -- System Control Space ------------------------------------------------
    def _scs_read(self, uc, offset, size, _):
        a = 0xE000E000 + (offset & ~3)
        if 0x100 <= offset < 0x120:
            v = sum(1 << (i % 32) for i in self.enabled if i // 32 == (offset - 0x100) // 4)
        elif 0x180 <= offset < 0x1A0:
            v = sum(1 << (i % 32) for i in self.enabled if i // 32 == (offset - 0x180) // 4)
        elif 0x200 <= offset < 0x220 or 0x280 <= offset < 0x2A0:
            w = (offset & 0x7F) // 4
            v = sum(1 << ((e - 16) % 32) for e in self.pending if e >= 16 and (e - 16) // 32 == w)
        elif 0x400 <= offset < 0x400 + NUM_IRQS:
            return int.from_bytes(self.prio[offset - 0x400:offset - 0x400 + size], "little")
        elif 0xD18 <= offset < 0xD24:
            return int.from_bytes(self.shpr[offset - 0xD18:offset - 0xD18 + size], "little")
        elif offset == 0x010:
            v = self.systick["ctrl"]
            self.systick["ctrl"] &= ~(1 << 16)  # COUNTFLAG clears on read
        elif offset == 0x014:
            v = self.systick["load"]
        elif offset == 0x018:
            v = self._systick_value()
        elif offset == 0xD04:
            v = (self.active[-1] if self.active else 0) | ((1 << 26) if 15 in self.pending else 0)
        else:
            v = self.scs.get(a, 0)
        return (v >> (8 * (offset & 3))) & ((1 << (8 * size)) - 1)

    def _scs_write(self, uc, offset, size, value, _):
        a = 0xE000E000 + (offset & ~3)
        if 0x100 <= offset < 0x120:
            self.enabled |= {32 * ((offset - 0x100) // 4) + b for b in range(32) if value >> b & 1}
        elif 0x180 <= offset < 0x1A0:
            self.enabled -= {32 * ((offset - 0x180) // 4) + b for b in range(32) if value >> b & 1}
        elif 0x200 <= offset < 0x220:
            self.pending |= {16 + 32 * ((offset - 0x200) // 4) + b for b in range(32) if value >> b & 1}
        elif 0x280 <= offset < 0x2A0:
            self.pending -= {16 + 32 * ((offset - 0x280) // 4) + b for b in range(32) if value >> b & 1}
        elif 0x400 <= offset < 0x400 + NUM_IRQS:
            for i in range(size):
                self.prio[offset - 0x400 + i] = (value >> (8 * i)) & 0xF0  # 4 priority bits (SVD nvicPrioBits)
        elif 0xD18 <= offset < 0xD24:
            for i in range(size):
                self.shpr[offset - 0xD18 + i] = (value >> (8 * i)) & 0xF0
        elif offset == 0x010:
            was = self.systick["ctrl"] & 1
            self.systick["ctrl"] = value & 7
            if value & 1 and not was:
                self.systick["val"] = self.systick["load"]
                self.systick["start"] = self.cycles
        elif offset == 0x014:
            self.systick["load"] = value & 0xFFFFFF
        elif offset == 0x018:
            self.systick["start"] = self.cycles
            self.systick["val"] = self.systick["load"]
        elif offset == 0xD04:
            if value & (1 << 26):
                self.pending.add(15)
            if value & (1 << 28):
                self.pending.add(14)
            if value & (1 << 31):
                self.pending.add(2)
        elif offset == 0xD0C:
            if value >> 16 == 0x05FA and value & 4:
                self.reset_requested = True
                self.uc.emu_stop()
            self.scs[a] = value & 0x700
        else:
            if size != 4:
                old = self.scs.get(a, 0)
                shift = 8 * (offset & 3)
                m = ((1 << (8 * size)) - 1) << shift
                value = (old & ~m) | ((value << shift) & m)
            self.scs[a] = value

    def _systick_period(self):
        # CLKSOURCE = 1: the processor clock; 0: HCLK/8 (RM0440 7.2).
        return (self.systick["load"] + 1) * (1 if self.systick["ctrl"] & 4 else 8)

    def _systick_value(self):
        st = self.systick
        if not st["ctrl"] & 1 or st["load"] == 0:
            return st["val"]
        div = 1 if st["ctrl"] & 4 else 8
        elapsed = (self.cycles - st.get("start", 0)) // div
        return st["load"] - (elapsed % (st["load"] + 1))

    def _systick_due(self):
        st = self.systick
        if not st["ctrl"] & 1 or st["load"] == 0:
            return None
        period = self._systick_period()
        start = st.get("start", 0)
        n = (self.cycles - start) // period + 1
        return start + n * period

    def _dwt_read(self, uc, offset, size, _):
        if offset == 0x4:
            return self.cyccnt() & 0xFFFFFFFF
        return self.dwt_ctrl if offset == 0 else 0

    def _dwt_write(self, uc, offset, size, value, _):
        if offset == 0:
            if value & 1 and not self.dwt_ctrl & 1:
                self.cyccnt_base = self.cycles - self._cyccnt_value
            self.dwt_ctrl = value
        elif offset == 4:
            self._cyccnt_value = value
            self.cyccnt_base = self.cycles - value

    _cyccnt_value = 0

    def cyccnt(self):
        """DWT CYCCNT: runs while DEMCR.TRCENA and DWT_CTRL.CYCCNTENA are set."""
        if self.dwt_ctrl & 1 and self.scs.get(0xE000EDFC, 0) & (1 << 24):
            return self.cycles - self.cyccnt_base
        return self._cyccnt_value

    # -- exceptions -----------------------------------------------------------
    def priority(self, exc):
        if exc == 2:
            return -2
        if exc == 3:
            return -1
        if exc >= 16:
            return self.prio[exc - 16]
        return self.shpr[exc - 4]

    def execution_priority(self):
        p = min((self.priority(e) for e in self.active), default=256)
        if self.uc.reg_read(R.UC_ARM_REG_PRIMASK) & 1:
            p = min(p, 0)
        return p

    def _ready(self, ignore_primask=False):
        """The pending exception that would preempt now, or None."""
        cand = [e for e in self.pending if e < 16 or (e - 16) in self.enabled]
        if not cand:
            return None
        best = min(cand, key=lambda e: (self.priority(e), e))
        if ignore_primask:
            cur = min((self.priority(e) for e in self.active), default=256)
        else:
            cur = self.execution_priority()
        return best if self.priority(best) < cur else None

    def raise_irq(self, irq):
        self.pending.add(16 + irq)

    def _enter(self, exc):
        uc = self.uc
        sp = uc.reg_read(R.UC_ARM_REG_SP)
        control = uc.reg_read(R.UC_ARM_REG_CONTROL)
        fp = bool(control & 4)
        words = 26 if fp else 8
        xpsr = uc.reg_read(R.UC_ARM_REG_XPSR)
        frame_sp = (sp - 4 * words) & ~7
        if frame_sp != sp - 4 * words:
            xpsr |= 1 << 9  # the frame was realigned: exception return undoes it
        else:
            xpsr &= ~(1 << 9)
        regs = [uc.reg_read(r) for r in GPR] + [self.pc, xpsr]
        if fp:
            regs += [uc.reg_read(s) for s in SREG] + [uc.reg_read(R.UC_ARM_REG_FPSCR), 0]
        uc.mem_write(frame_sp, struct.pack("<%dI" % words, *regs))
        if frame_sp + 4 * words > SRAM + SRAM_SIZE + CCM_SIZE or frame_sp < SRAM:
            self.fail("exception frame at 0x%08X outside the SRAM (stack overflow)" % frame_sp)
        uc.reg_write(R.UC_ARM_REG_SP, frame_sp)
        base = 0xF1 if self.active else 0xF9
        uc.reg_write(R.UC_ARM_REG_LR, 0xFFFFFF00 | (base & ~0x10 if fp else base))
        if fp:
            uc.reg_write(R.UC_ARM_REG_CONTROL, control & ~4)
        self.pending.discard(exc)
        self.active.append(exc)
        vtor = self.scs.get(0xE000ED08, 0) or FLASH
        if vtor < FLASH:
            vtor += FLASH  # flash aliased at 0 when booting from it
        vector, = struct.unpack("<I", uc.mem_read(vtor + 4 * exc, 4))
        if vector == 0:
            self.fail("exception %d taken with no vector" % exc)
        self.pc = vector & ~1
        uc.reg_write(R.UC_ARM_REG_PC, vector | 1)

    def _return(self, exc_return):
        uc = self.uc
        if not self.active:
            self.fail("exception return 0x%08X in thread mode" % exc_return)
            return
        fp = not exc_return & 0x10
        words = 26 if fp else 8
        sp = uc.reg_read(R.UC_ARM_REG_SP)
        vals = struct.unpack("<%dI" % words, uc.mem_read(sp, 4 * words))
        for r, v in zip(GPR, vals):
            uc.reg_write(r, v)
        pc, xpsr = vals[6], vals[7]
        if fp:
            for s, v in zip(SREG, vals[8:24]):
                uc.reg_write(s, v)
            uc.reg_write(R.UC_ARM_REG_FPSCR, vals[24])
        uc.reg_write(R.UC_ARM_REG_SP, sp + 4 * words + (4 if xpsr & (1 << 9) else 0))
        control = uc.reg_read(R.UC_ARM_REG_CONTROL)
        uc.reg_write(R.UC_ARM_REG_CONTROL, (control | 4) if fp else (control & ~4))
        uc.reg_write(R.UC_ARM_REG_XPSR, xpsr & ~(1 << 9) & ~0x1FF)
        self.active.pop()
        self.pc = pc
        nxt = self._ready()
        if nxt is not None:  # tail-chain
            self._enter(nxt)
        else:
            uc.reg_write(R.UC_ARM_REG_PC, pc | 1)

    def _on_exception(self, uc, intno, _):
        pc = uc.reg_read(R.UC_ARM_REG_PC)
        if intno == EXCP_EXCEPTION_EXIT and pc >= 0xFFFFFF00:
            self._return(pc | 1)
        elif intno == EXCP_BKPT:
            self.fail("BKPT: the firmware stopped (DefaultHandler: an unexpected exception %s)"
                      % (self.active[-1] if self.active else "in thread mode"))
        else:
            self.fail("CPU exception %d (UsageFault/HardFault in the image)" % intno)

    def _on_wfi(self, uc, address, size, _):
        # Sleep: park the core on the idle loop; the run loop skips time to the
        # next event and resumes after the WFI when an interrupt is pending.
        self.wfi_resume = address + 2
        self.sleeping = True
        # The longest stretch awake (to the slice start: +-MAX_SLICE): the
        # receiver loop's burst (a window's end, and the blocks it delays).
        if self.awake_since is not None:  # not the boot, up to the first sleep
            self.longest_awake = max(self.longest_awake, self.cycles - self.awake_since)
        uc.reg_write(R.UC_ARM_REG_PC, IDLE_LOOP | 1)

    # -- running --------------------------------------------------------------
    def stall(self):
        """Hangs the main loop (interrupts still run): the watchdog test."""
        if self.active:
            return False
        self.wfi_resume = self.pc = STALL_LOOP
        self.sleeping = True
        self.stalled_at = self.cycles
        return True

    def _in_it_block(self):
        return self.pc in self.it_states

    def _restore_it_state(self):
        state = self.it_states.get(self.pc)
        if state is not None:
            x = self.uc.reg_read(R.UC_ARM_REG_XPSR) & ~((3 << 25) | (0x3F << 10))
            self.uc.reg_write(R.UC_ARM_REG_XPSR, x | ((state & 3) << 25) | ((state >> 2) << 10))

    def take_interrupts(self):
        """Between slices: wake from WFI, enter whatever preempts."""
        if self.sleeping:
            if self._ready(ignore_primask=True) is None:
                return
            if self.wfi_resume == STALL_LOOP and self._ready() is None:
                return  # a hung loop with interrupts masked: nothing can run
            self.sleeping = False
            self.awake_since = self.cycles
            self.pc = self.wfi_resume
        if self._in_it_block():
            return
        nxt = self._ready()
        if nxt is not None:
            self._enter(nxt)

    def run_until(self, t_end):
        """Runs the image until virtual cycle t_end, a fault, or a reset request."""
        board = self.board
        while self.cycles < t_end and self.fault is None and not self.reset_requested:
            due = board.next_event(self.cycles)
            st = self._systick_due()
            if st is not None:
                due = st if due is None else min(due, st)
            limit = t_end if due is None else min(due, t_end)
            if self.sleeping:
                self.idle_cycles += max(0, limit - self.cycles)
                self.cycles = max(self.cycles, limit)
            else:
                n = max(1, min(MAX_SLICE, limit - self.cycles))
                if self._ready(ignore_primask=True) is not None and self._ready() is None:
                    # Masked by PRIMASK (SleepUntil's CPSID ... CPSIE): step to the CPSIE so
                    # the interrupt is taken there, as on the core, not a slice later.
                    self.masked_steps += 1
                    n = 1 if self.masked_steps <= 64 else n
                else:
                    self.masked_steps = 0
                self._restore_it_state()
                self.slice_end = self.cycles + n
                try:
                    self.uc.emu_start(self.pc | 1, 0, count=n)
                except UcError as e:
                    if self.fault is None:
                        self.fault = "PC 0x%08X: %s" % (self.uc.reg_read(R.UC_ARM_REG_PC), e)
                    break
                self.cycles += n
                pc = self.uc.reg_read(R.UC_ARM_REG_PC)
                self.pc = pc
                if IDLE_LOOP <= pc < IDLE_LOOP + IDLE_BYTES:
                    # Asleep since the WFI: the sled position counts the idle part of the slice.
                    self.idle_cycles += (pc - IDLE_LOOP) // 2
                    self.sleeping = True
                    self.pc = IDLE_LOOP
                elif STALL_LOOP <= pc < STALL_LOOP + 0x1000:
                    self.sleeping = True
                    self.pc = STALL_LOOP
            if st is not None and self.cycles >= st:
                self.systick["ctrl"] |= 1 << 16
                if self.systick["ctrl"] & 2:
                    self.pending.add(15)
            board.advance(self.cycles)
            if self.fault is None:
                self.take_interrupts()
        return self.fault
