"""The STM32G474's peripherals on the virtual NUCLEO-G474RE: every access goes
through the SVD check (svd.Device.check), and the peripherals the board uses
have small behaviour models. Register and field names are the SVD's; the
rules below that the SVD cannot hold (timing tables, clock limits, request
numbers, trigger codes) are RM0440's and DS12288's, each stated once here.

Models (all time in SYSCLK cycles of the core's virtual clock):
  RCC    ready flags follow their enable bits; SYSCLK / HCLK / PCLK1 / PCLK2
         from the PLL and prescaler fields; PLL limits; the AHB /2 step above
         80 MHz; peripheral accesses need their clock enable bit
  PWR    range 1 boost (VOS = 1, R1MODE = 0) needed above 150 MHz
  FLASH  LATENCY must be legal for HCLK at every clock change (FLASH_WS)
  GPIO   MODER / AFR -> the pin map
  TIM6   update rate from PSC / ARR and the timer clock; TRGO (MMS = update)
  ADC    DEEPPWD / ADVREGEN (20 us start-up), ADCAL self-clearing, ADEN ->
         ADRDY; dual regular simultaneous mode (ADCx_Common CCR); a
         conversion per trigger from the capture ("analogue front end": the
         capture's channel wired to the pin of the converted ADC input),
         resolution, offset, alignment; conversion time vs trigger period
  DMAMUX request routing; DMA1 circular peripheral->memory transfers with
         PSIZE / MSIZE, HT / TC flags and interrupts
  USART2 BRR -> baud, frame time per byte, TXE / TC and their interrupts;
         the bytes shifted out are the UART stream
  FDCAN1 nominal / data bit timing; the TX FIFO in message RAM -> frames
         (candump log, timestamps from the virtual clock)
  IWDG   start / unlock / reload, prescaler and reload -> timeout, the kick
         intervals; expiry resets the board (the run ends there)
"""
from fractions import Fraction

from svd import AccessError

HSE_HZ = 24_000_000       # NUCLEO-G474RE: 24 MHz crystal (X3)
HSI_HZ = 16_000_000
LSI_HZ = 32_000           # IWDG clock, typical (DS12288: 29.5..34 kHz)

# RM0440 table 9: the highest HCLK for each flash LATENCY (wait states) per
# voltage range. Range 1 boost = VOS 1 with R1MODE 0.
FLASH_WS = {
    "range1_boost": [34e6, 68e6, 102e6, 136e6, 170e6],
    "range1_normal": [30e6, 60e6, 90e6, 120e6, 150e6],
    "range2": [12e6, 24e6, 26e6],
}
PLL_INPUT_HZ = (2.66e6, 16e6)     # after PLLM (DS12288)
PLL_VCO_HZ = (96e6, 344e6)
SYSCLK_MAX_HZ = {"range1_boost": 170e6, "range1_normal": 150e6, "range2": 26e6}
ADC_VREG_STARTUP_S = 20e-6        # tADCVREG_STUP
ADC_CAL_CYCLES = 116              # ADC clock cycles of a calibration (RM0440 21.4.8)
ADC_MAX_HZ = 60e6
# DMAMUX1 request inputs (RM0440 table 91) and ADC external triggers (tables
# 163/164): only the ones this board may use are modelled.
DMAMUX_REQUEST = {5: "ADC1", 36: "ADC2", 37: "ADC3", 38: "ADC4", 39: "ADC5"}
ADC_EXTSEL_TIM6_TRGO = 13
# ADC inputs by pin (DS12288 table 13), the pins of the wiring table.
ADC_INPUT_PIN = {("ADC1", 1): "PA0", ("ADC2", 1): "PA0", ("ADC1", 2): "PA1", ("ADC2", 2): "PA1",
                 ("ADC3", 1): "PB1", ("ADC1", 12): "PB1", ("ADC4", 4): "PB14", ("ADC1", 5): "PB14"}
# SMPx codes -> sampling cycles; RES -> conversion cycles (12.5 at 12 bits).
ADC_SAMPLE_CYCLES = [2.5, 6.5, 12.5, 24.5, 47.5, 92.5, 247.5, 640.5]
ADC_RES_BITS = [12, 10, 8, 6]
ADC_PAIRS = {"ADC12_Common": ("ADC1", "ADC2"), "ADC345_Common": ("ADC3", "ADC4")}
FDCAN_RAM, FDCAN_RAM_BYTES = 0x4000A400, 0x350   # per instance, FDCAN1 first
# FDCAN IR bits by ILS group (RM0440 FDCAN_ILS): RXFIFO0, RXFIFO1, SMSG (HPM,
# TC, TCF), TFERR (TFE, TEFN, TEFF, TEFL), MISC (TSW, MRAF, TOO), BERR (ELO,
# EP), PERR (EW, BO, WDI, PEA, PED, ARA).
FDCAN_ILS_GROUPS = (0x7, 0x38, 0x1C0, 0x1E00, 0xE000, 0x30000, 0xFC0000)
FDCAN_TX_BUFFERS, FDCAN_TX_ELEMENT = 0x278, 18 * 4
FD_DLC_BYTES = [0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64]
MMIO_RANGES = [(0x40000000, 0x30000), (0x48000000, 0x2000), (0x50000000, 0x1000)]
# Peripheral -> the RCC enable field its registers need.
CLOCK_ENABLE = {"TIM6": ("APB1ENR1", "TIM6EN"), "USART2": ("APB1ENR1", "USART2EN"),
                "FDCAN1": ("APB1ENR1", "FDCANEN"), "PWR": ("APB1ENR1", "PWREN"),
                "DMA1": ("AHB1ENR", "DMA1EN"), "DMAMUX": ("AHB1ENR", "DMAMUX1EN"),
                "FLASH": ("AHB1ENR", "FLASHEN"), "GPIOA": ("AHB2ENR", "GPIOAEN"),
                "GPIOB": ("AHB2ENR", "GPIOBEN"), "ADC1": ("AHB2ENR", "ADC12EN"),
                "ADC2": ("AHB2ENR", "ADC12EN"), "ADC12_Common": ("AHB2ENR", "ADC12EN"),
                "ADC3": ("AHB2ENR", "ADC345EN"), "ADC4": ("AHB2ENR", "ADC345EN"),
                "ADC345_Common": ("AHB2ENR", "ADC345EN")}


class Board:
    def __init__(self, core, device, capture, wiring, flip=None):
        """capture: list of frames (tuples, one int per channel); wiring:
        pin -> capture channel index; flip: (peripheral, register, field)
        whose lowest bit is inverted in every write (the mutation check)."""
        self.core, self.dev, self.uc = core, device, core.uc
        self.capture, self.wiring, self.flip = capture, wiring, flip
        self.regs = {a: r.reset for a, r in device.by_address.items()}
        self._reg_cache = {}
        self.idle_reasons = {}           # why an ADC pair did not convert
        self.ram = bytearray(FDCAN_RAM_BYTES * 3)
        self.errors = []
        self.log = []                    # notable events (time, text)
        self.uart = bytearray()
        self.can_frames = []             # (t_s, id, fd, brs, data)
        self.hclk_history = []
        self.ahb_div2_since = None
        # time-driven state
        self.adc = {n: {"vreg_on": None, "cal_done": None, "rdy_at": None, "started": False}
                    for n in ("ADC1", "ADC2", "ADC3", "ADC4", "ADC5")}
        self.tim6_start = None
        self.tim6_period = None
        self.triggers_done = 0           # TIM6 TRGO events handled
        self.dma_buf = {}                # channel -> (address, bytearray) pending memory writes
        self.uart_shift_end = None       # cycle the byte in the shift register ends
        self.uart_tdr = None
        self.uart_byte_cycles = None
        self.can_queue = []              # (end cycle, element index, frame)
        self.can_busy_until = 0
        self.iwdg = {"running": False, "unlocked": False, "last_kick": None, "kicks": [], "sr_until": 0}
        self.watchdog_reset_at = None
        self.samples_used = 0
        self.adc_overruns = 0
        for base, size in MMIO_RANGES:
            self.uc.mmio_map(base, size, self._read, base, self._write, base)
        core.board = self

    # -- helpers ---------------------------------------------------------------
    def reg(self, peripheral, name):
        key = (peripheral, name)
        r = self._reg_cache.get(key)
        if r is None:
            r = self._reg_cache[key] = self.dev.register(peripheral, name)
        return r

    def get(self, peripheral, name, field=None):
        r = self.reg(peripheral, name)
        v = self.regs[r.address]
        return v if field is None else r.get(v, field)

    def set(self, peripheral, name, field, value):
        r = self.reg(peripheral, name)
        self.regs[r.address] = r.put(self.regs[r.address], field, value)

    def error(self, text):
        self.errors.append("t=%.6f s: %s" % (self.seconds(), text))
        self.core.fail(text)

    def seconds(self, cycles=None):
        c = self.core.cycles if cycles is None else cycles
        return c / self.sysclk() if self.sysclk() else 0.0

    # -- clocks ----------------------------------------------------------------
    def voltage_mode(self):
        vos = self.get("PWR", "CR1", "VOS")
        if vos == 2:
            return "range2"
        return "range1_normal" if self.get("PWR", "CR5", "R1MODE") else "range1_boost"

    def pll_hz(self):
        src = self.get("RCC", "PLLCFGR", "PLLSRC")
        fin = {2: HSI_HZ, 3: HSE_HZ}.get(src, 0)
        m = self.get("RCC", "PLLCFGR", "PLLM") + 1
        n = self.get("RCC", "PLLCFGR", "PLLN")
        r = 2 * (self.get("RCC", "PLLCFGR", "PLLR") + 1)
        return fin, fin / m, fin / m * n, fin / m * n / r

    def sysclk(self):
        sws = self.get("RCC", "CFGR", "SWS")
        if sws == 3:
            return self.pll_hz()[3]
        return HSE_HZ if sws == 2 else HSI_HZ

    def hclk(self):
        hpre = self.get("RCC", "CFGR", "HPRE")
        div = 1 if hpre < 8 else [2, 4, 8, 16, 64, 128, 256, 512][hpre - 8]
        return self.sysclk() / div

    def pclk(self, n):
        ppre = self.get("RCC", "CFGR", "PPRE%d" % n)
        return self.hclk() / (1 if ppre < 4 else 2 ** (ppre - 3))

    def timer_clock(self, n):
        return self.pclk(n) * (1 if self.get("RCC", "CFGR", "PPRE%d" % n) < 4 else 2)

    def required_latency(self, hclk):
        for ws, limit in enumerate(FLASH_WS[self.voltage_mode()]):
            if hclk <= limit:
                return ws
        return None

    def check_clock_rules(self):
        mode = self.voltage_mode()
        hclk = self.hclk()
        if self.sysclk() > SYSCLK_MAX_HZ[mode]:
            self.error("SYSCLK %.0f Hz above the %s limit %.0f Hz (PWR CR1.VOS / CR5.R1MODE)"
                       % (self.sysclk(), mode, SYSCLK_MAX_HZ[mode]))
        need = self.required_latency(hclk)
        have = self.get("FLASH", "ACR", "LATENCY")
        if need is None or have < need:
            self.error("FLASH ACR.LATENCY %d is too few wait states for HCLK %.0f Hz in %s (RM0440 table 9 needs %s)"
                       % (have, hclk, mode, need))
        if not self.hclk_history or self.hclk_history[-1][1] != hclk:
            self.hclk_history.append((self.core.cycles, hclk))

    # -- access ----------------------------------------------------------------
    def _pc(self):
        return self.uc.reg_read(0x0B)  # UC_ARM_REG_PC

    def _read(self, uc, offset, size, base):
        address = base + offset
        if FDCAN_RAM <= address < FDCAN_RAM + len(self.ram):
            i = address - FDCAN_RAM
            return int.from_bytes(self.ram[i:i + size], "little")
        try:
            reg = self.dev.check(address, size, False, 0, 0)
            self._need_clock(reg)
            v = self.read_reg(reg)
        except AccessError as e:
            self.error(str(e))
            return 0
        return (v >> (8 * (address & 3))) & ((1 << (8 * size)) - 1)

    def _write(self, uc, offset, size, value, base):
        address = base + offset
        if FDCAN_RAM <= address < FDCAN_RAM + len(self.ram):
            i = address - FDCAN_RAM
            self.ram[i:i + size] = (value & ((1 << (8 * size)) - 1)).to_bytes(size, "little")
            return
        reg = self.dev.by_address.get(address & ~3)
        if reg is not None and size != 4:
            shift = 8 * (address & 3)
            m = ((1 << (8 * size)) - 1) << shift
            value = (self.regs[reg.address] & ~m) | ((value << shift) & m)
        try:
            reg = self.dev.check(address, size, True, value, self.regs.get(address & ~3, 0))
            self._need_clock(reg)
            if self.flip and (reg.peripheral, reg.name) == self.flip[:2]:
                value ^= 1 << reg.field(self.flip[2]).lsb
            self.write_reg(reg, value)
        except AccessError as e:
            self.error(str(e))

    def _need_clock(self, reg):
        need = CLOCK_ENABLE.get(reg.peripheral)
        if need and not self.get("RCC", need[0], need[1]):
            raise AccessError("%s accessed with its clock off (RCC %s.%s = 0)" % (reg.label(), need[0], need[1]))

    def store(self, reg, value):
        old = self.regs[reg.address]
        self.regs[reg.address] = (value & ~reg.read_only_bits) | (old & reg.read_only_bits)

    def read_reg(self, reg):
        handler = getattr(self, "r_%s_%s" % (reg.peripheral, reg.name.split("_")[-1]), None)
        kind = getattr(self, "r_%s" % _kind(reg.peripheral), None)
        if handler:
            return handler(reg)
        if kind:
            return kind(reg)
        return self.regs[reg.address]

    def write_reg(self, reg, value):
        handler = getattr(self, "w_%s_%s" % (reg.peripheral, reg.name.split("_")[-1]), None)
        kind = getattr(self, "w_%s" % _kind(reg.peripheral), None)
        if handler:
            handler(reg, value)
        elif kind:
            kind(reg, value)
        else:
            self.store(reg, value)

    # -- RCC -------------------------------------------------------------------
    def w_RCC_CR(self, reg, value):
        if reg.get(value, "HSEBYP"):
            raise AccessError("RCC.CR.HSEBYP set: the NUCLEO's HSE is a crystal, not a clock input")
        old = self.regs[reg.address]
        v = value & ~reg.read_only_bits
        for on, rdy in (("HSION", "HSIRDY"), ("HSEON", "HSERDY"), ("PLLON", "PLLRDY")):
            v = reg.put(v, rdy, reg.get(v, on))  # ready follows enable (start-up time not modelled)
        if reg.get(v, "PLLON") and not reg.get(old, "PLLON"):
            fin, fref, vco, fr = self.pll_hz()
            src = self.get("RCC", "PLLCFGR", "PLLSRC")
            if src == 3 and not reg.get(v, "HSERDY") or src == 2 and not reg.get(v, "HSIRDY") or src in (0, 1):
                raise AccessError("RCC.CR.PLLON with the PLL source (PLLSRC %d) not ready" % src)
            if not PLL_INPUT_HZ[0] <= fref <= PLL_INPUT_HZ[1] or not PLL_VCO_HZ[0] <= vco <= PLL_VCO_HZ[1]:
                raise AccessError("PLL out of range: input %.0f Hz (2.66..16 MHz), VCO %.0f Hz (96..344 MHz)" % (fref, vco))
        if self.get("RCC", "CFGR", "SWS") == 3 and not reg.get(v, "PLLON"):
            raise AccessError("RCC.CR.PLLON cleared while the PLL is SYSCLK")
        self.regs[reg.address] = v

    def w_RCC_PLLCFGR(self, reg, value):
        if self.get("RCC", "CR", "PLLON"):
            raise AccessError("RCC.PLLCFGR written while the PLL is on")
        self.store(reg, value)

    def w_RCC_CFGR(self, reg, value):
        sw = reg.get(value, "SW")
        ready = {0: None, 1: "HSIRDY", 2: "HSERDY", 3: "PLLRDY"}[sw]
        if ready and not self.get("RCC", "CR", ready):
            raise AccessError("RCC.CFGR.SW = %d with %s clear" % (sw, ready))
        if sw == 3 and not self.get("RCC", "PLLCFGR", "PLLREN"):
            raise AccessError("RCC.CFGR.SW = PLL with PLLCFGR.PLLREN (the R output) off")
        before_sys = self.sysclk()
        before_hpre = self.get("RCC", "CFGR", "HPRE")
        self.store(reg, value)
        self.set("RCC", "CFGR", "SWS", sw)
        after_sys = self.sysclk()
        hpre = self.get("RCC", "CFGR", "HPRE")
        # RM0440 6.1.5: switching SYSCLK above 80 MHz goes through AHB /2 for 1 us.
        if after_sys > 80e6 and before_sys <= 80e6:
            if hpre != 8:
                raise AccessError("SYSCLK switched to %.0f Hz without the AHB /2 step (RM0440 6.1.5)" % after_sys)
            self.ahb_div2_since = self.core.cycles
        if after_sys > 80e6 and before_hpre == 8 and hpre < 8 and self.ahb_div2_since is not None:
            # Register accesses are known to a slice: the longest the wait can have been.
            waited = (self.core.slice_end - self.ahb_div2_since) / after_sys
            if waited < 1e-6:
                raise AccessError("AHB /2 step lasted %.2f us, RM0440 6.1.5 asks for 1 us" % (waited * 1e6))
        self.check_clock_rules()

    # -- PWR, FLASH ------------------------------------------------------------
    def w_PWR_CR5(self, reg, value):
        self.store(reg, value)
        self.check_clock_rules()

    def w_PWR_CR1(self, reg, value):
        self.store(reg, value)
        self.check_clock_rules()

    def w_FLASH_ACR(self, reg, value):
        self.store(reg, value)
        self.check_clock_rules()

    # -- TIM6 ------------------------------------------------------------------
    def w_TIM6_EGR(self, reg, value):
        if value & 1:  # UG: shadow registers loaded, counter restarts
            self.tim6_reload()

    def w_TIM6_CR1(self, reg, value):
        was = self.get("TIM6", "CR1", "CEN")
        self.store(reg, value)
        if reg.get(value, "CEN") and not was:
            self.tim6_reload()
            self.tim6_start = self.core.cycles
            self.triggers_done = 0
            self.log.append((self.seconds(), "TIM6 started: %.3f Hz" % self.tim6_rate()))
        elif not reg.get(value, "CEN"):
            self.tim6_start = None

    def tim6_reload(self):
        psc = self.get("TIM6", "PSC")
        arr = self.get("TIM6", "ARR")
        clk = self.timer_clock(1)
        self.tim6_period = Fraction(int(self.sysclk())) * (psc + 1) * (arr + 1) / Fraction(int(clk))

    def tim6_rate(self):
        return self.sysclk() / float(self.tim6_period) if self.tim6_period else 0.0

    def tim6_trgo_is_update(self):
        return self.get("TIM6", "CR2", "MMS") == 2

    # -- GPIO ------------------------------------------------------------------
    def pin_map(self):
        out = {}
        for port in ("A", "B"):
            moder = self.get("GPIO" + port, "MODER")
            afrl, afrh = self.get("GPIO" + port, "AFRL"), self.get("GPIO" + port, "AFRH")
            reset = self.reg("GPIO" + port, "MODER").reset
            for pin in range(16):
                mode = (moder >> (2 * pin)) & 3
                if mode == (reset >> (2 * pin)) & 3 and not (port == "B" and pin in (1, 14)) \
                        and not (port == "A" and pin in (0, 1)):
                    continue
                af = ((afrl if pin < 8 else afrh) >> (4 * (pin % 8))) & 0xF
                out["P%s%d" % (port, pin)] = ["input", "output", "af%d" % af, "analog"][mode]
        return out

    def w_GPIOA_BSRR(self, reg, value):
        self.gpio_bsrr("GPIOA", value)

    def w_GPIOB_BSRR(self, reg, value):
        self.gpio_bsrr("GPIOB", value)

    def gpio_bsrr(self, port, value):
        odr = self.get(port, "ODR")
        odr = (odr | (value & 0xFFFF)) & ~(value >> 16)
        if port == "GPIOA" and (odr ^ self.get(port, "ODR")) & (1 << 5) and odr & (1 << 5):
            self.epochs = getattr(self, "epochs", 0) + 1
        self.regs[self.reg(port, "ODR").address] = odr

    # -- ADC -------------------------------------------------------------------
    def adc_clock(self, common):
        ck = self.get(common, "CCR", "CKMODE")
        if ck:
            return self.hclk() / [1, 1, 2, 4][ck]
        sel = self.get("RCC", "CCIPR", "ADC12SEL" if common == "ADC12_Common" else "ADC345SEL")
        presc = self.get(common, "CCR", "PRESC")
        div = [1, 2, 4, 6, 8, 10, 12, 16, 32, 64, 128, 256][presc] if presc < 12 else 256
        return {1: self.pll_hz()[2] / 2, 2: self.sysclk()}.get(sel, 0) / div  # PLLP: not configured here

    def common_of(self, name):
        return "ADC12_Common" if name in ("ADC1", "ADC2") else "ADC345_Common"

    def r_ADC(self, reg):
        name = reg.peripheral
        st = self.adc[name]
        v = self.regs[reg.address]
        now = self.core.cycles
        if reg.name == "CR":
            if st["cal_done"] is not None and now >= st["cal_done"]:
                v = reg.put(v, "ADCAL", 0)
                st["cal_done"] = None
                self.regs[reg.address] = v
        elif reg.name == "ISR":
            if st["rdy_at"] is not None and now >= st["rdy_at"]:
                v = reg.put(v, "ADRDY", 1)
                st["rdy_at"] = None
                self.regs[reg.address] = v
        return v

    def w_ADC(self, reg, value):
        name = reg.peripheral
        st = self.adc[name]
        now = self.core.cycles
        if reg.name == "ISR":  # rc_w1 flags
            self.regs[reg.address] &= ~value
            return
        if reg.name != "CR":
            if self.get(name, "CR", "ADSTART") and reg.name in ("CFGR", "SMPR1", "SMPR2", "SQR1", "OFR1"):
                raise AccessError("%s written during conversions (ADSTART = 1)" % reg.label())
            self.store(reg, value)
            return
        old = self.regs[reg.address]
        # ADEN, ADDIS, ADSTART, ADSTP, ADCAL are set-only (writing 0 has no effect).
        v = old
        for f in ("ADVREGEN", "DEEPPWD", "ADCALDIF"):
            v = reg.put(v, f, reg.get(value, f))
        if reg.get(v, "DEEPPWD") and reg.get(v, "ADVREGEN"):
            raise AccessError("%s.CR: ADVREGEN set while DEEPPWD = 1" % name)
        if reg.get(v, "ADVREGEN") and not reg.get(old, "ADVREGEN"):
            st["vreg_on"] = now
        fadc = self.adc_clock(self.common_of(name))
        regulator_ready = st["vreg_on"] is not None and \
            (self.core.slice_end - st["vreg_on"]) / self.sysclk() >= ADC_VREG_STARTUP_S
        if reg.get(value, "ADCAL"):
            if reg.get(old, "ADEN"):
                raise AccessError("%s.CR.ADCAL with ADEN = 1" % name)
            if not regulator_ready:
                raise AccessError("%s.CR.ADCAL before the regulator's 20 us start-up" % name)
            if fadc <= 0:
                raise AccessError("%s.CR.ADCAL with no ADC clock (CCR.CKMODE = 0, RCC CCIPR ADCxSEL none)" % name)
            v = reg.put(v, "ADCAL", 1)
            st["cal_done"] = now + int(ADC_CAL_CYCLES * self.sysclk() / fadc) + 1
        if reg.get(value, "ADEN") and not reg.get(old, "ADEN"):
            if reg.get(v, "ADCAL") or not regulator_ready:
                raise AccessError("%s.CR.ADEN during calibration or before the regulator start-up" % name)
            v = reg.put(v, "ADEN", 1)
            st["rdy_at"] = now + int(2 * self.sysclk() / fadc) + 1
        if reg.get(value, "ADSTART"):
            if not self.get(name, "ISR", "ADRDY"):
                raise AccessError("%s.CR.ADSTART before ADRDY" % name)
            v = reg.put(v, "ADSTART", 1)
            st["started"] = True
        if reg.get(value, "ADDIS") or reg.get(value, "ADSTP"):
            raise AccessError("%s.CR: ADDIS / ADSTP not modelled" % name)
        self.regs[reg.address] = v

    def adc_conversion_cycles(self, name):
        """(sampling + conversion) ADC clock cycles of the one channel of SQR1."""
        ch = self.get(name, "SQR1", "SQ1")
        smpr, field = ("SMPR1", "SMP%d" % ch) if ch <= 9 else ("SMPR2", "SMP%d" % ch)
        smp = self.get(name, smpr, field)
        bits = ADC_RES_BITS[self.get(name, "CFGR", "RES")]
        return ADC_SAMPLE_CYCLES[smp] + bits + 0.5

    def adc_conversion_s(self, common):
        fadc = self.adc_clock(common)
        return max(self.adc_conversion_cycles(n) for n in ADC_PAIRS[common]) / fadc if fadc else float("inf")

    def adc_converter(self, name):
        """The conversion of `name` as its registers set it up now: a function
        of the capture frame giving the DR value (registers do not change while
        the board catches up, so this is built once per catch-up)."""
        ch = self.get(name, "SQR1", "SQ1")
        if self.get(name, "SQR1", "L") != 0:
            self.error("%s: SQR1.L = %d: only one conversion per trigger is modelled" % (name, self.get(name, "SQR1", "L")))
        pin = ADC_INPUT_PIN.get((name, ch))
        if pin is None or pin not in self.wiring:
            self.error("%s converts IN%d, which is not a wired anode (%s)" % (name, ch, pin))
            return lambda frame: 0
        port, num = "GPIO" + pin[1], int(pin[2:])
        if (self.get(port, "MODER") >> (2 * num)) & 3 != 3:
            self.error("%s_IN%d: pin %s is not in analog mode" % (name, ch, pin))
        index = self.wiring[pin]
        bits = ADC_RES_BITS[self.get(name, "CFGR", "RES")]
        ofr = self.reg(name, "OFR1")
        o = self.regs[ofr.address]
        offset, sign, saturate = 0, -1, False
        if ofr.get(o, "OFFSET1_EN") and ofr.get(o, "OFFSET1_CH") == ch:
            offset = ofr.get(o, "OFFSET1") >> (12 - bits)
            sign = 1 if ofr.get(o, "OFFSETPOS") else -1
            saturate = bool(ofr.get(o, "SATEN"))
        left = 16 - bits if self.get(name, "CFGR", "ALIGN") else 0
        top = (1 << bits) - 1

        def convert(frame):
            # The capture is signed 12-bit LSBs around mid-scale: the pin's voltage.
            value = (min(4095, max(0, frame[index] + 2048)) >> (12 - bits)) + sign * offset
            if saturate:
                value = max(0, min(top, value))
            return (value << left) & 0xFFFF
        return convert

    def adc_pair_ready(self, common):
        """Converting on TIM6 TRGO in dual regular simultaneous mode?"""
        master, slave = ADC_PAIRS[common]
        if self.get(common, "CCR", "DUAL") != 6:
            return "%s CCR.DUAL = %d is not regular simultaneous (6)" % (common, self.get(common, "CCR", "DUAL"))
        for n in (master, slave):
            if not self.get(n, "CR", "ADEN") or not self.get(n, "ISR", "ADRDY"):
                return "%s not enabled" % n
        if not self.adc[master]["started"]:
            return "%s: ADSTART not set" % master
        if self.get(master, "CFGR", "EXTEN") != 1 or self.get(master, "CFGR", "EXTSEL") != ADC_EXTSEL_TIM6_TRGO:
            return "%s: trigger is not TIM6_TRGO rising (EXTEN %d, EXTSEL %d)" % (
                master, self.get(master, "CFGR", "EXTEN"), self.get(master, "CFGR", "EXTSEL"))
        return None

    # -- DMA -------------------------------------------------------------------
    def r_DMA1_ISR(self, reg):
        return self.regs[reg.address]

    def w_DMA1_IFCR(self, reg, value):
        isr = self.reg("DMA1", "ISR")
        clear = 0
        for ch in range(8):
            if value >> (4 * ch) & 1:   # CGIFx clears all the channel's flags
                clear |= 0xF << (4 * ch)
            clear |= value & (0xE << (4 * ch))
        self.regs[isr.address] &= ~clear
        self.update_irqs()

    def w_DMA(self, reg, value):
        self.store(reg, value)
        if reg.name.startswith("CCR"):
            ch = int(reg.name[3:])
            if reg.get(value, "EN"):
                self.dma_channel_start(ch)

    w_DMA1 = w_DMA

    def dma_channel_start(self, ch):
        ccr = self.reg("DMA1", "CCR%d" % ch)
        v = self.regs[ccr.address]
        if ccr.get(v, "MEM2MEM") or ccr.get(v, "DIR"):
            self.error("DMA1 channel %d: only peripheral-to-memory is modelled" % ch)
        n = self.get("DMA1", "CNDTR%d" % ch)
        if n == 0:
            self.error("DMA1 channel %d enabled with CNDTR = 0" % ch)
        mar = self.get("DMA1", "CMAR%d" % ch)
        size = 1 << ccr.get(v, "MSIZE")
        if not 0x20000000 <= mar <= 0x20018000 - n * size:
            self.error("DMA1 channel %d memory 0x%08X..+%d is not SRAM1/SRAM2 (the DMA cannot reach CCM SRAM or flash)"
                       % (ch, mar, n * size))
        if ccr.get(v, "PSIZE") == 3 or ccr.get(v, "MSIZE") == 3:
            self.error("DMA1 channel %d: PSIZE / MSIZE 3 is reserved" % ch)
        self.dma_state = getattr(self, "dma_state", {})
        self.dma_state[ch] = {"left": n, "reload": n, "index": 0}

    def dma_channels_for(self, request_name):
        out = []
        for ch in range(1, 9):
            rid = self.get("DMAMUX", "C%dCR" % (ch - 1), "DMAREQ_ID")
            if DMAMUX_REQUEST.get(rid) == request_name and self.get("DMA1", "CCR%d" % ch, "EN"):
                out.append(ch)
        return out

    def dma_transfer(self, ch):
        st = self.dma_state.get(ch)
        if st is None or st["left"] == 0:
            return
        ccr = self.reg("DMA1", "CCR%d" % ch)
        v = self.regs[ccr.address]
        par = self.get("DMA1", "CPAR%d" % ch)
        preg = self.dev.by_address.get(par & ~3)
        if preg is None:
            self.error("DMA1 channel %d CPAR 0x%08X is not a register" % (ch, par))
            return
        data = self.read_reg(preg) >> (8 * (par & 3))
        psize, msize = 1 << ccr.get(v, "PSIZE"), 1 << ccr.get(v, "MSIZE")
        data &= (1 << (8 * psize)) - 1
        data &= (1 << (8 * msize)) - 1       # a narrower memory side keeps the low bytes
        mar = self.get("DMA1", "CMAR%d" % ch)
        offset = st["index"] * msize if ccr.get(v, "MINC") else 0
        addr = mar + offset
        buf = self.dma_buf.get(ch)
        if buf is not None and buf[0] + len(buf[1]) == addr:
            buf[1].extend(data.to_bytes(msize, "little"))
        else:
            self.flush_dma(ch)
            self.dma_buf[ch] = (addr, bytearray(data.to_bytes(msize, "little")))
        st["index"] += 1
        st["left"] -= 1
        self.dma_transfers = getattr(self, "dma_transfers", 0) + 1
        isr = self.reg("DMA1", "ISR")
        shift = 4 * (ch - 1)
        flags = 0
        if st["left"] == st["reload"] // 2:
            flags |= 0x4 | 0x1        # HTIF, GIF
        if st["left"] == 0:
            flags |= 0x2 | 0x1        # TCIF, GIF
            if ccr.get(v, "CIRC"):
                st["left"], st["index"] = st["reload"], 0
        if flags:
            self.flush_dma(ch)
            self.regs[isr.address] |= flags << shift
        self.regs[self.reg("DMA1", "CNDTR%d" % ch).address] = st["left"] or (st["reload"] if ccr.get(v, "CIRC") else 0)

    def flush_dma(self, ch):
        buf = self.dma_buf.pop(ch, None)
        if buf:
            self.uc.mem_write(buf[0], bytes(buf[1]))

    def dma_irq_level(self, ch):
        isr = self.get("DMA1", "ISR") >> (4 * (ch - 1))
        ccr = self.reg("DMA1", "CCR%d" % ch)
        v = self.regs[ccr.address]
        return bool((isr & 2 and ccr.get(v, "TCIE")) or (isr & 4 and ccr.get(v, "HTIE")))

    # -- USART2 ----------------------------------------------------------------
    def usart_clock(self):
        sel = self.get("RCC", "CCIPR", "USART2SEL")
        return {0: self.pclk(1), 1: self.sysclk(), 2: HSI_HZ}.get(sel, 32768)

    def usart_baud(self):
        brr = self.get("USART2", "BRR")
        presc = self.get("USART2", "PRESC", "PRESCALER")
        div = [1, 2, 4, 6, 8, 10, 12, 16, 32, 64, 128, 256][presc] if presc < 12 else 256
        fck = self.usart_clock() / div
        if self.get("USART2", "CR1", "OVER8"):
            usartdiv = (brr & 0xFFF0) | ((brr & 7) << 1)
            return 2 * fck / usartdiv if usartdiv else 0.0
        return fck / brr if brr else 0.0

    def usart_frame_bits(self):
        m = self.get("USART2", "CR1", "M1") << 1 | self.get("USART2", "CR1", "M0")
        data = {0: 8, 1: 9, 2: 7}.get(m, 8)
        stop = {0: 1, 1: 0.5, 2: 2, 3: 1.5}[self.get("USART2", "CR2", "STOP")]
        return 1 + data + stop

    def r_USART2_ISR(self, reg):
        v = self.regs[reg.address]
        v = reg.put(v, "TXE", 1 if self.uart_tdr is None else 0)
        v = reg.put(v, "TC", 1 if self.uart_tdr is None and self.uart_shift_end is None else 0)
        v = reg.put(v, "TEACK", self.get("USART2", "CR1", "TE"))
        return v

    def w_USART2_TDR(self, reg, value):
        if not (self.get("USART2", "CR1", "UE") and self.get("USART2", "CR1", "TE")):
            raise AccessError("USART2.TDR written with UE / TE off")
        if self.uart_tdr is not None:
            raise AccessError("USART2.TDR written while TXE = 0 (a byte lost)")
        if self.get("USART2", "CR1", "FIFOEN"):
            raise AccessError("USART2 FIFO mode not modelled")
        self.uart_tdr = value & 0xFF
        self.uart_move()
        self.update_irqs()

    def w_USART2_CR1(self, reg, value):
        old = self.regs[reg.address]
        if reg.get(old, "UE"):
            for f in ("OVER8", "M0", "M1", "PCE", "PS"):
                if reg.get(old, f) != reg.get(value, f):
                    raise AccessError("USART2.CR1.%s changed while UE = 1" % f)
        self.store(reg, value)
        self.update_irqs()

    def w_USART2_BRR(self, reg, value):
        if self.get("USART2", "CR1", "UE"):
            raise AccessError("USART2.BRR written while UE = 1")
        if value < 16:
            raise AccessError("USART2.BRR = %d: below 16 is not allowed" % value)
        self.store(reg, value)

    def uart_move(self):
        """TDR -> shift register when it is free; the byte joins the stream."""
        if self.uart_tdr is not None and self.uart_shift_end is None:
            baud = self.usart_baud()
            self.uart_byte_cycles = self.usart_frame_bits() * self.sysclk() / baud
            self.uart.append(self.uart_tdr)
            self.uart_tdr = None
            self.uart_shift_end = self.core.cycles + int(round(self.uart_byte_cycles))

    # -- FDCAN1 ----------------------------------------------------------------
    def fdcan_clock(self):
        sel = self.get("RCC", "CCIPR", "FDCANSEL")
        pdiv = self.get("FDCAN1", "CKDIV", "PDIV")
        fin = {0: HSE_HZ, 2: self.pclk(1)}.get(sel, 0)
        return fin / (1 if pdiv == 0 else 2 * pdiv)

    def fdcan_timing(self):
        f = self.fdcan_clock()
        nb = self.reg("FDCAN1", "NBTP")
        v = self.regs[nb.address]
        ntq = 1 + nb.get(v, "NTSEG1") + 1 + nb.get(v, "NTSEG2") + 1
        nominal = f / ((nb.get(v, "NBRP") + 1) * ntq)
        nsp = (1 + nb.get(v, "NTSEG1") + 1) / ntq
        db = self.reg("FDCAN1", "DBTP")
        v = self.regs[db.address]
        dtq = 1 + db.get(v, "DTSEG1") + 1 + db.get(v, "DTSEG2") + 1
        data = f / ((db.get(v, "DBRP") + 1) * dtq)
        dsp = (1 + db.get(v, "DTSEG1") + 1) / dtq
        return nominal, nsp, data, dsp

    def w_FDCAN(self, reg, value):
        cccr = self.get("FDCAN1", "CCCR")
        protected = reg.name.split("_")[-1] in ("NBTP", "DBTP", "TXBC", "RXGFC", "TDCR", "TEST", "CKDIV")
        if protected and not (cccr & 3) == 3:
            raise AccessError("%s written without CCCR.INIT and CCE (protected configuration)" % reg.label())
        name = reg.name.split("_")[-1]
        if name == "CCCR":
            v = value
            if not reg.get(value, "INIT"):
                v = reg.put(v, "CCE", 0)  # leaving INIT clears CCE
            if reg.get(self.regs[reg.address], "INIT") == 0 and reg.get(value, "CCE") and not reg.get(value, "INIT"):
                raise AccessError("FDCAN1.CCCR.CCE set without INIT")
            self.regs[reg.address] = v
            if not reg.get(v, "INIT"):
                self.log.append((self.seconds(), "FDCAN1 running"))
            return
        if name == "TXBAR":
            self.fdcan_request(value & 7)
            return
        if name == "IR":  # flags: write 1 to clear
            self.regs[reg.address] &= ~value
            return
        self.store(reg, value)

    w_FDCAN1 = w_FDCAN

    def r_FDCAN1_TXFQS(self, reg):
        busy = {i for _, i, _ in self.can_queue}
        free = 3 - len(busy)
        put = self.can_put if hasattr(self, "can_put") else 0
        get = self.can_queue[0][1] if self.can_queue else put
        v = free | (get << 8) | (put << 16) | ((1 << 21) if free == 0 else 0)
        return v

    def fdcan_request(self, bits):
        if self.get("FDCAN1", "CCCR", "INIT"):
            raise AccessError("FDCAN1.TXBAR with CCCR.INIT = 1 (not in normal operation)")
        self.can_put = getattr(self, "can_put", 0)
        for index in range(3):
            if not bits >> index & 1:
                continue
            if index != self.can_put:
                raise AccessError("FDCAN1.TXBAR: element %d requested, the FIFO put index is %d" % (index, self.can_put))
            if any(i == index for _, i, _ in self.can_queue):
                raise AccessError("FDCAN1.TXBAR: element %d already pending" % index)
            at = FDCAN_TX_BUFFERS + FDCAN_TX_ELEMENT * index
            t0 = int.from_bytes(self.ram[at:at + 4], "little")
            t1 = int.from_bytes(self.ram[at + 4:at + 8], "little")
            xtd = t0 >> 30 & 1
            ident = t0 & 0x1FFFFFFF if xtd else (t0 >> 18) & 0x7FF
            dlc = (t1 >> 16) & 0xF
            brs, fdf = t1 >> 20 & 1, t1 >> 21 & 1
            if fdf and not self.get("FDCAN1", "CCCR", "FDOE"):
                raise AccessError("FDCAN1: an FD frame (FDF) with CCCR.FDOE = 0")
            if brs and not self.get("FDCAN1", "CCCR", "BRSE"):
                brs = 0
            n = FD_DLC_BYTES[dlc] if fdf else min(dlc, 8)
            data = bytes(self.ram[at + 8:at + 8 + n])
            nominal, _, data_rate, _ = self.fdcan_timing()
            # Bits without stuffing: arbitration + control + CRC + ACK/EOF/IFS.
            if fdf:
                arb, tail = 1 + 11 + 1 + 1 + 1 + 1 + 1, 1 + 1 + 7 + 3
                fast = 1 + 4 + 8 * n + (21 if n > 16 else 17) + 1 + 4
                seconds = (arb + tail) / nominal + fast / (data_rate if brs else nominal)
            else:
                seconds = (1 + 11 + 3 + 4 + 8 * n + 16 + 2 + 7 + 3) / nominal
            start = max(self.core.cycles, self.can_busy_until)
            end = start + int(seconds * self.sysclk())
            self.can_busy_until = end
            self.can_queue.append((end, index, (ident, fdf, brs, data)))
            self.can_put = (self.can_put + 1) % 3

    # -- IWDG ------------------------------------------------------------------
    def w_IWDG_KR(self, reg, value):
        key = value & 0xFFFF
        w = self.iwdg
        if key == 0xCCCC:
            w["running"] = True
            w["last_kick"] = self.core.cycles
        elif key == 0x5555:
            w["unlocked"] = True
        elif key == 0xAAAA:
            if w["last_kick"] is not None and w["running"]:
                w["kicks"].append(self.core.cycles - w["last_kick"])
            w["last_kick"] = self.core.cycles
            w["unlocked"] = False
        else:
            w["unlocked"] = False

    def w_IWDG(self, reg, value):
        if reg.name in ("PR", "RLR", "WINR") and not self.iwdg["unlocked"]:
            raise AccessError("IWDG.%s written without the 0x5555 unlock" % reg.name)
        self.store(reg, value)
        self.iwdg["sr_until"] = self.core.cycles + int(5 * self.sysclk() / LSI_HZ)

    def r_IWDG_SR(self, reg):
        if self.core.cycles < self.iwdg["sr_until"]:
            return 3
        return 0

    def iwdg_timeout_cycles(self):
        div = 4 << self.get("IWDG", "PR", "PR")
        return int((self.get("IWDG", "RLR", "RL") + 1) * div * self.sysclk() / LSI_HZ)

    def iwdg_deadline(self):
        w = self.iwdg
        if not w["running"]:
            return None
        return w["last_kick"] + self.iwdg_timeout_cycles()

    # -- time ------------------------------------------------------------------
    def trigger_time(self, k):
        """Cycle at which the k-th TIM6 update's conversions are in CDR."""
        conv = self.adc_conversion_s("ADC12_Common") * self.sysclk()
        return self.tim6_start + int((k + 1) * self.tim6_period) + int(conv)

    def next_event(self, now):
        cands = []
        if self.tim6_start is not None and self.tim6_period and self.samples_used < len(self.capture):
            # The next DMA half/full boundary of a running channel (the HT/TC
            # flags); conversions between boundaries are caught up in advance().
            lefts = [st["left"] - (st["reload"] // 2 if st["left"] > st["reload"] // 2 else 0)
                     for st in getattr(self, "dma_state", {}).values() if st["left"] > 0]
            if lefts:
                cands.append(self.trigger_time(self.triggers_done + min(lefts) - 1))
        if self.uart_shift_end is not None:
            cands.append(self.uart_shift_end)
        if self.can_queue:
            cands.append(self.can_queue[0][0])
        d = self.iwdg_deadline()
        if d is not None:
            cands.append(d)
        return min(cands) if cands else None

    def advance(self, now):
        """Everything time-driven up to cycle `now`, in time order."""
        if self.tim6_start is not None and self.tim6_period and self.tim6_trgo_is_update() and \
                self.samples_used < len(self.capture) and self.trigger_time(self.triggers_done) <= now:
            self.check_conversion_time()
            pairs = []
            for common, (master, slave) in ADC_PAIRS.items():
                why = self.adc_pair_ready(common)
                if why:
                    self.idle_reasons.setdefault(common, why)
                    continue
                mdma = self.get(common, "CCR", "MDMA")
                # In dual mode the master's request carries the pair (MDMA);
                # without MDMA no request is modelled (the data stays in DR).
                channels = self.dma_channels_for(master) if mdma else []
                pairs.append((self.adc_converter(master), self.adc_converter(slave), mdma, channels,
                              self.reg(master, "DR").address, self.reg(slave, "DR").address,
                              self.reg(common, "CDR").address))
            while self.samples_used < len(self.capture) and self.trigger_time(self.triggers_done) <= now:
                self.triggers_done += 1
                frame = self.capture[self.samples_used]
                for conv_m, conv_s, mdma, channels, dr_m, dr_s, cdr in pairs:
                    m, sl = conv_m(frame), conv_s(frame)
                    self.regs[dr_m], self.regs[dr_s] = m, sl
                    # CDR: MDMA 2 packs the two 16-bit results, MDMA 3 their low bytes.
                    self.regs[cdr] = ((sl & 0xFF) << 8) | (m & 0xFF) if mdma == 3 else (sl << 16) | m
                    for ch in channels:
                        self.dma_transfer(ch)
                self.samples_used += 1
        for ch in list(self.dma_buf):
            self.flush_dma(ch)
        while self.uart_shift_end is not None and self.uart_shift_end <= now:
            self.uart_shift_end = None
            self.uart_move()
        while self.can_queue and self.can_queue[0][0] <= now:
            end, index, (ident, fdf, brs, data) = self.can_queue.pop(0)
            self.can_frames.append((self.seconds(end), ident, fdf, brs, data))
            # IR.TC for an element whose TXBTIE bit is set; IR.TFE once the FIFO is empty.
            ir = self.reg("FDCAN1", "IR")
            flags = (1 << 7) if self.get("FDCAN1", "TXBTIE", "TIE") >> index & 1 else 0
            if not self.can_queue:
                flags |= 1 << 9
            self.regs[ir.address] |= flags
        d = self.iwdg_deadline()
        if d is not None and now >= d:
            self.watchdog_reset_at = self.seconds(d)
            self.core.reset_requested = True
        self.update_irqs()

    def check_conversion_time(self):
        period_s = float(self.tim6_period) / self.sysclk()
        for common in ADC_PAIRS:
            fadc = self.adc_clock(common)
            if fadc > ADC_MAX_HZ:
                self.error("%s clock %.0f Hz above %.0f Hz" % (common, fadc, ADC_MAX_HZ))
            conv = self.adc_conversion_s(common)
            if conv >= period_s:
                self.error("%s: a conversion takes %.3f us, longer than the trigger period %.3f us"
                           % (common, conv * 1e6, period_s * 1e6))
        return period_s

    def update_irqs(self):
        irq = self.dev.interrupts
        for ch in range(1, 9):
            if self.dma_irq_level(ch):
                self.core.raise_irq(irq["DMA1_CH%d" % ch])
        cr1 = self.reg("USART2", "CR1")
        v = self.regs[cr1.address]
        txe = self.uart_tdr is None
        tc = txe and self.uart_shift_end is None
        if (cr1.get(v, "TXEIE") and txe) or (cr1.get(v, "TCIE") and tc):
            self.core.raise_irq(irq["USART2"])
        else:
            self.core.pending.discard(16 + irq["USART2"])
        # FDCAN1: IR & IE, each flag on the line its ILS group selects, gated
        # by ILE (RM0440 FDCAN interrupt management). A line's pending bit set
        # by software (NVIC ISPR) stays: the level only adds to it.
        active = self.get("FDCAN1", "IR") & self.get("FDCAN1", "IE")
        ils, ile = self.get("FDCAN1", "ILS"), self.get("FDCAN1", "ILE")
        lines = [0, 0]
        for group, bits in enumerate(FDCAN_ILS_GROUPS):
            if active & bits:
                lines[ils >> group & 1] = 1
        for line in (0, 1):
            if lines[line] and ile >> line & 1:
                self.core.raise_irq(irq["FDCAN1_IT%d" % line])

    # -- report ------------------------------------------------------------------
    def report(self):
        nominal, nsp, data, dsp = self.fdcan_timing()
        mode = self.voltage_mode()
        kicks = self.iwdg["kicks"]
        sys = self.sysclk()
        return {
            "sysclk_hz": sys, "hclk_hz": self.hclk(), "pclk1_hz": self.pclk(1), "pclk2_hz": self.pclk(2),
            "voltage_mode": mode, "flash_latency": self.get("FLASH", "ACR", "LATENCY"),
            "flash_latency_required": self.required_latency(self.hclk()),
            "hclk_history": [(c, h) for c, h in self.hclk_history],
            "tim6_rate_hz": self.tim6_rate(),
            "adc_clock_hz": {c: self.adc_clock(c) for c in ADC_PAIRS},
            "adc_conversion_s": {c: self.adc_conversion_s(c) for c in ADC_PAIRS},
            "adc_idle": self.idle_reasons,
            "usart2_baud": self.usart_baud(),
            "usart2_frame_bits": self.usart_frame_bits(),
            "fdcan_nominal_bps": nominal, "fdcan_nominal_sample_point": nsp,
            "fdcan_data_bps": data, "fdcan_data_sample_point": dsp,
            "fdcan_fd": bool(self.get("FDCAN1", "CCCR", "FDOE")), "fdcan_brs": bool(self.get("FDCAN1", "CCCR", "BRSE")),
            "pins": self.pin_map(),
            "iwdg_timeout_s": self.iwdg_timeout_cycles() / sys if self.iwdg["running"] else None,
            "iwdg_max_kick_interval_s": max(kicks) / sys if kicks else None,
            "watchdog_reset_at_s": self.watchdog_reset_at,
            "samples_converted": self.samples_used,
            "dma_transfers": getattr(self, "dma_transfers", 0),
            "uart_bytes": len(self.uart), "can_frames": len(self.can_frames),
            "epoch_pulses": getattr(self, "epochs", 0),
            "errors": self.errors,
        }


def _kind(peripheral):
    """The model family of a peripheral instance (ADC1..5 -> ADC, ...)."""
    for prefix in ("ADC", "DMA", "IWDG", "FDCAN"):
        if peripheral.startswith(prefix) and not peripheral.endswith("_Common") and peripheral != "DMAMUX":
            return prefix
    return peripheral
