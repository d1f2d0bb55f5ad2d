"""ST's SVD of the STM32G474 (third_party/svd/STM32G474.svd.xz) as a register
map: every peripheral's registers with their fields, access and reset value,
and the rule check every access of the virtual board goes through.

The peripheral models name registers and fields as the SVD does, so a bit
position comes from ST's description, never from our reading of RM0440.
"""
import lzma
import xml.etree.ElementTree as ET

# The SVD places a peripheral called "FDCAN" at 0x4000A400, which is the
# FDCAN message RAM (RM0440 2.2.2); its registers are the ones FDCAN1..3
# derive at their own bases. The RAM is memory, not registers.
NOT_REGISTERS = {"FDCAN"}


class AccessError(Exception):
    """An access the SVD does not allow (the test fails with it)."""


def _int(text):
    text = text.strip().lower()
    if text.startswith("#"):
        return int(text[1:].replace("x", "0"), 2)
    return int(text, 0)


class Field:
    def __init__(self, name, lsb, width, access):
        self.name, self.lsb, self.width, self.access = name, lsb, width, access
        self.mask = ((1 << width) - 1) << lsb


class Register:
    def __init__(self, peripheral, name, address, size, access, reset, fields):
        self.peripheral, self.name, self.address = peripheral, name, address
        self.size, self.access, self.reset, self.fields = size, access, reset, fields
        self.defined = 0
        for f in fields.values():
            self.defined |= f.mask
        self.read_only_bits = 0
        for f in fields.values():
            if f.access == "read-only":
                self.read_only_bits |= f.mask

    def field(self, name):
        try:
            return self.fields[name]
        except KeyError:
            raise KeyError("SVD: %s.%s has no field %s" % (self.peripheral, self.name, name)) from None

    def get(self, value, name):
        f = self.field(name)
        return (value & f.mask) >> f.lsb

    def put(self, value, name, v):
        f = self.field(name)
        return (value & ~f.mask) | ((v << f.lsb) & f.mask)

    def label(self):
        return "%s.%s" % (self.peripheral, self.name)


class Peripheral:
    def __init__(self, name, base, size, registers, interrupts):
        self.name, self.base, self.size = name, base, size
        self.registers, self.interrupts = registers, interrupts  # name -> Register, name -> irq


class Device:
    """The SVD's peripherals, by name and by address."""

    def __init__(self, path):
        # Kept xz-compressed in the repository (2.9 MB as XML, ST's file unchanged).
        with (lzma.open(path) if str(path).endswith(".xz") else open(path, "rb")) as f:
            root = ET.parse(f).getroot()
        default_size = _int(root.findtext("size", "0x20"))
        default_access = root.findtext("access", "read-write")
        default_reset = _int(root.findtext("resetValue", "0"))
        raw = {p.findtext("name"): p for p in root.iter("peripheral")}
        self.peripherals = {}
        self.by_address = {}
        self.interrupts = {}
        for name, p in raw.items():
            if name in NOT_REGISTERS:
                continue
            src = raw[p.get("derivedFrom")] if p.get("derivedFrom") else p
            base = _int(p.findtext("baseAddress"))
            block = src.find("addressBlock")
            size = _int(block.findtext("size")) if block is not None else 0x400
            irqs = {i.findtext("name"): int(i.findtext("value")) for i in p.iter("interrupt")}
            self.interrupts.update(irqs)
            registers = {}
            for r in src.iter("register"):
                rname = r.findtext("name")
                rsize = _int(r.findtext("size", hex(default_size)))
                raccess = r.findtext("access", default_access)
                fields = {}
                for f in r.iter("field"):
                    fname = f.findtext("name")
                    if fname is None:
                        continue
                    if f.findtext("bitOffset") is not None:
                        lsb, width = _int(f.findtext("bitOffset")), _int(f.findtext("bitWidth", "1"))
                    elif f.findtext("lsb") is not None:
                        lsb = _int(f.findtext("lsb"))
                        width = _int(f.findtext("msb")) - lsb + 1
                    else:
                        msb, lsb = (int(x) for x in f.findtext("bitRange").strip("[]").split(":"))
                        width = msb - lsb + 1
                    fields[fname] = Field(fname, lsb, width, f.findtext("access", raccess))
                reg = Register(name, rname, base + _int(r.findtext("addressOffset")), rsize, raccess,
                               _int(r.findtext("resetValue", hex(default_reset))), fields)
                registers[rname] = reg
                self.by_address[reg.address] = reg
            self.peripherals[name] = Peripheral(name, base, size, registers, irqs)

    def register(self, peripheral, name):
        """A register by the SVD's names; a "<peripheral>_" prefix the SVD
        puts on some names (RCC_CR, TIM6_CR1, FDCAN_CCCR) may be left out."""
        p = self.peripherals[peripheral]
        for candidate in (name, "%s_%s" % (peripheral, name)):
            if candidate in p.registers:
                return p.registers[candidate]
        for rname, reg in p.registers.items():
            if rname.endswith("_" + name):
                return reg
        raise KeyError("SVD: %s has no register %s" % (peripheral, name))

    def peripheral_at(self, address):
        for p in self.peripherals.values():
            if p.base <= address < p.base + p.size:
                return p
        return None

    def check(self, address, size, write, value, current):
        """The register an access hits, or AccessError naming what is wrong.
        For a write, value is the (word) value written and current the
        register's present contents: reserved bits must keep their reset
        value; read-only fields are ignored by the hardware."""
        reg = self.by_address.get(address & ~3)
        if reg is None:
            p = self.peripheral_at(address)
            where = ("a hole in %s (offset 0x%X)" % (p.name, address - p.base)) if p else "no peripheral"
            raise AccessError("0x%08X: not a register of the SVD (%s)" % (address, where))
        # Registers narrower than 32 bits sit in a word slot that word accesses
        # may use (RM0440: peripherals take half-word and word accesses).
        if (address & 3) + size > max(reg.size // 8, 4):
            raise AccessError("%s: %d-byte access at 0x%08X crosses the register" % (reg.label(), size, address))
        if not write:
            if reg.access == "write-only":
                raise AccessError("%s is write-only and was read" % reg.label())
            return reg
        if reg.access == "read-only":
            raise AccessError("%s is read-only and was written (0x%08X)" % (reg.label(), value))
        if size == 4:
            reserved = ~reg.defined & 0xFFFFFFFF
            if (value ^ reg.reset) & reserved:
                raise AccessError("%s: write 0x%08X changes reserved bits 0x%08X (reset value 0x%08X)"
                                  % (reg.label(), value, (value ^ reg.reset) & reserved, reg.reset))
        return reg
