"""GPS input a truck can trust: fix qualities, RMC void status, GST age, and a fuzz of
at least 100,000 generated sentences and byte streams (valid checksums among them).

The fuzz has two generators of the same sentences: Hypothesis, which leans on edge cases
and shrinks a failure to its smallest stream, and a seeded ``random.Random`` twin that
draws the bulk of the 100,000 in a second, where Hypothesis took a minute and a half."""

import math
import random
from functools import reduce

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fleet.hardware.nmea import TRUSTED_QUALITIES, NmeaReader, sentences

DATUM = (42.3601, -71.0942, 10.0)
FUZZ_SENTENCES = 100_000
PER_EXAMPLE = 50
FUZZ = settings(
    max_examples=100,
    deadline=None,
    derandomize=True,  # the same sentences on every machine
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


def checksummed(body: str) -> bytes:
    """``$body*CS`` with the checksum NMEA 0183 defines: XOR of the characters of ``body``."""
    cs = reduce(lambda a, c: a ^ ord(c), body, 0)
    return f"${body}*{cs:02X}\r\n".encode("ascii", "replace")


def gga(stamp="120000.00", quality="1", hdop="0.9", lat="4221.606000", lon="07105.652000"):
    return checksummed(f"GPGGA,{stamp},{lat},N,{lon},W,{quality},12,{hdop},10.0,M,0.0,M,,")


def rmc(stamp="120000.00", status="A"):
    return checksummed(f"GPRMC,{stamp},{status},4221.606000,N,07105.652000,W,0.0,0.0,120126,,")


def gst(stamp="120000.00", sigma="0.020"):
    return checksummed(f"GPGST,{stamp},{sigma},{sigma},{sigma},0.0,{sigma},{sigma},{sigma}")


def test_the_sentences_helper_agrees_with_the_checksum_here():
    epoch = sentences(3.0, 4.0, DATUM, 100.0, 2.0, 45.0, 0.02).split(b"\r\n")[0]
    assert checksummed(epoch[1 : epoch.index(b"*")].decode()).strip() == epoch


@pytest.mark.parametrize("quality", ["1", "2", "4", "5"])
def test_trusted_qualities_give_a_fix(quality):
    reader = NmeaReader(DATUM)
    (fix,) = reader.feed(gga(quality=quality))
    assert fix.quality == int(quality) and abs(fix.sigma - 0.9) < 1e-12  # HDOP x UERE 1 m


@pytest.mark.parametrize("quality", ["0", "3", "6", "7", "8"])
def test_dead_reckoning_manual_and_simulator_fixes_are_refused(quality):
    reader = NmeaReader(DATUM)
    assert reader.feed(gga(quality=quality)) == []
    assert reader.counts["fixes"] == 0
    assert reader.counts["no-fix" if quality == "0" else f"quality-{quality}"] == 1


def test_the_trusted_qualities_are_configurable():
    assert TRUSTED_QUALITIES == (1, 2, 4, 5)
    assert len(NmeaReader(DATUM, qualities=(1, 2, 4, 5, 6)).feed(gga(quality="6"))) == 1
    assert NmeaReader(DATUM, qualities=(4,)).feed(gga(quality="1")) == []


def test_rmc_void_invalidates_its_epochs_fix():
    reader = NmeaReader(DATUM)
    assert len(reader.feed(rmc("115959.00") + gga("120000.00") + rmc("120000.00", "A"))) == 1
    assert reader.feed(gga("120001.00") + rmc("120001.00", "V")) == []  # GGA first, then void
    assert reader.feed(rmc("120002.00", "V") + gga("120002.00")) == []  # void first, then GGA
    assert reader.counts["void-fix"] == 2
    (fix,) = reader.feed(gga("120003.00") + rmc("120003.00", "A"))  # the next valid epoch is back
    assert fix.time.second == 3


def test_a_gga_whose_rmc_never_comes_is_given_out_by_the_next_gga():
    reader = NmeaReader(DATUM)
    reader.feed(rmc("115959.00"))
    assert reader.feed(gga("120000.00")) == []  # waits for its epoch's RMC
    (late,) = reader.feed(gga("120001.00"))
    assert late.time.second == 0


def test_gst_accuracy_expires_and_falls_back_to_hdop_times_uere():
    """The issue's capture: a 0.02 m GST, then empty GSTs, then a GGA 94 s later with HDOP 9."""
    reader = NmeaReader(DATUM, uere=1.5, gst_max_age_s=2.0)
    (fresh,) = reader.feed(gst("120000.00") + gga("120001.00", hdop="9.0"))
    assert fresh.sigma == pytest.approx(0.02)
    empty = checksummed("GPGST,120010.00,,,,,,,")
    (stale,) = reader.feed(empty + empty + gga("120134.00", hdop="9.0"))
    assert stale.sigma == pytest.approx(9.0 * 1.5)
    assert reader.counts["gst-empty"] == 2


def test_a_non_numeric_hdop_with_a_valid_checksum_is_a_bad_sentence_not_a_crash():
    reader = NmeaReader(DATUM)
    assert reader.feed(gga(hdop="x.y")) == []
    assert reader.counts["bad-field"] == 1 and reader.counts["bad"] == 1


# -- fuzz ---------------------------------------------------------------------------------

FIELD = st.text(
    alphabet=st.characters(min_codepoint=32, max_codepoint=126, exclude_characters="$*\r\n"), max_size=12
)
NUMERIC = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(str), st.integers().map(str), FIELD)
UNTRUSTED_QUALITIES = ["0", "3", "6", "7", "8", "9", "", "-1", "01x", "1.5", "nan"]
UNTRUSTED = st.sampled_from(UNTRUSTED_QUALITIES)


@st.composite
def untrusted_gga(draw):
    """A well-formed, checksummed GGA whose fix quality must give no fix: half of them
    otherwise a good fix, so that only the quality stands between them and a fix."""
    if draw(st.booleans()):
        return gga(quality=draw(UNTRUSTED))
    return gga(draw(FIELD), draw(UNTRUSTED), draw(NUMERIC), draw(NUMERIC), draw(NUMERIC))


@st.composite
def any_sentence(draw, with_gga: bool = True):
    """Checksummed sentences of every type the reader reads, with fields of any text,
    and raw bytes (no checksum, binary, truncated); ``with_gga=False``: every kind but
    GGA, drawn so rather than filtered (a filter's rejections cost the fuzz a minute)."""
    kind = draw(st.integers(0 if with_gga else 1, 5))
    if kind == 0:
        return gga(draw(FIELD), draw(st.sampled_from(["1", "2", "4", "5", "0", "6", "8", ""])), draw(NUMERIC))
    if kind == 1:
        return rmc(draw(FIELD), draw(st.sampled_from(["A", "V", "", "X"])))
    if kind == 2:
        return gst(draw(FIELD), draw(NUMERIC))
    if kind == 3:
        fields = draw(st.lists(FIELD, max_size=20))
        talkers = ["GPGGA", "GNGGA"] if with_gga else []
        talker = draw(st.sampled_from([*talkers, "GPRMC", "GPGST", "GPGSV", "PUBX", "XX"]))
        return checksummed(",".join([talker, *fields]))
    if kind == 4:
        return draw(st.binary(max_size=90)) + b"\r\n"
    return draw(st.binary(max_size=90))  # no line end: joins its neighbour


FED = {"sentences": 0}


def check_no_fix(stream, chunk):
    """Untrusted GGAs among any other sentences and bytes: nothing raises, no fix comes out."""
    data = b"".join(stream)
    reader = NmeaReader(DATUM)
    fixes = [f for i in range(0, len(data), chunk) for f in reader.feed(data[i : i + chunk])]
    assert fixes == [] and reader.counts["fixes"] == 0
    FED["sentences"] += len(stream)


def check_same_sane_fixes(stream, chunk):
    """Any sentences, cut into chunks anywhere: the same fixes as fed whole, each from a
    trusted GGA, with finite metres and a positive sigma."""
    data = b"".join(stream)
    whole = NmeaReader(DATUM).feed(data)
    reader = NmeaReader(DATUM)
    chunked = [f for i in range(0, len(data), chunk) for f in reader.feed(data[i : i + chunk])]
    assert [(f.east, f.north, f.sigma) for f in chunked] == [(f.east, f.north, f.sigma) for f in whole]
    trusted = sum(s.count(b"GGA,") for s in stream)
    assert len(whole) <= trusted
    for fix in whole:
        assert fix.quality in TRUSTED_QUALITIES and fix.sigma > 0
        assert abs(fix.east) < 2.1e7 and abs(fix.north) < 2.1e7
    FED["sentences"] += len(stream)


@settings(FUZZ)
@given(
    st.lists(
        st.one_of(untrusted_gga(), any_sentence(with_gga=False).filter(lambda s: b"GGA" not in s)),
        min_size=PER_EXAMPLE,
        max_size=PER_EXAMPLE,
    ),
    st.integers(1, 64),
)
def test_fuzz_no_exception_and_no_fix_from_sentences_that_give_none(stream, chunk):
    check_no_fix(stream, chunk)


@settings(FUZZ)
@given(st.lists(any_sentence(), min_size=PER_EXAMPLE, max_size=PER_EXAMPLE), st.integers(1, 64))
def test_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes(stream, chunk):
    check_same_sane_fixes(stream, chunk)


class Draw:
    """The strategies above, drawn from a seeded ``random.Random``: the same kinds of
    sentence, fields and bytes, with the float edge values Hypothesis favours."""

    EDGE_FLOATS = [0.0, -0.0, math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, 1.5, -1.0]
    CHARS = [chr(c) for c in range(32, 127) if chr(c) not in "$*"]

    def __init__(self, seed):
        self.rng = random.Random(seed)

    def field(self):
        return "".join(self.rng.choices(self.CHARS, k=self.rng.randint(0, 12)))

    def numeric(self):
        kind = self.rng.randrange(4)
        if kind == 0:
            return str(self.rng.choice(self.EDGE_FLOATS))
        if kind == 1:
            return str(self.rng.uniform(-1, 1) * 10.0 ** self.rng.randint(-300, 300))
        if kind == 2:
            return str(self.rng.randint(-(2**70), 2**70))
        return self.field()

    def binary(self):
        return self.rng.randbytes(self.rng.randint(0, 90))

    def untrusted_gga(self):
        quality = self.rng.choice(UNTRUSTED_QUALITIES)
        if self.rng.random() < 0.5:
            return gga(quality=quality)
        return gga(self.field(), quality, self.numeric(), self.numeric(), self.numeric())

    def sentence(self, with_gga=True):
        kind = self.rng.randint(0 if with_gga else 1, 5)
        if kind == 0:
            return gga(self.field(), self.rng.choice(["1", "2", "4", "5", "0", "6", "8", ""]), self.numeric())
        if kind == 1:
            return rmc(self.field(), self.rng.choice(["A", "V", "", "X"]))
        if kind == 2:
            return gst(self.field(), self.numeric())
        if kind == 3:
            talkers = ["GPGGA", "GNGGA"] if with_gga else []
            talker = self.rng.choice([*talkers, "GPRMC", "GPGST", "GPGSV", "PUBX", "XX"])
            return checksummed(",".join([talker, *(self.field() for _ in range(self.rng.randint(0, 20)))]))
        return self.binary() + (b"\r\n" if kind == 4 else b"")

    def without_a_trusted_gga(self):
        if self.rng.random() < 0.5:
            return self.untrusted_gga()
        while b"GGA" in (sentence := self.sentence(with_gga=False)):  # raw bytes can spell it
            pass
        return sentence


def bulk_streams(seed, draw_sentence):
    """``FUZZ_SENTENCES`` sentences, as streams of ``PER_EXAMPLE``, each with its chunk size."""
    draw = Draw(seed)
    for _ in range(FUZZ_SENTENCES // PER_EXAMPLE):
        yield [draw_sentence(draw) for _ in range(PER_EXAMPLE)], draw.rng.randint(1, 64)


def test_bulk_fuzz_no_exception_and_no_fix_from_sentences_that_give_none():
    for stream, chunk in bulk_streams(1, Draw.without_a_trusted_gga):
        check_no_fix(stream, chunk)


def test_bulk_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes():
    for stream, chunk in bulk_streams(2, Draw.sentence):
        check_same_sane_fixes(stream, chunk)


def test_the_fuzz_fed_at_least_100k_sentences():
    """Runs after the fuzz tests (file order): their sentences are counted."""
    if FED["sentences"] == 0:  # run alone: run the bulk fuzz here
        test_bulk_fuzz_no_exception_and_no_fix_from_sentences_that_give_none()
        test_bulk_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes()
    assert FED["sentences"] >= 2 * FUZZ_SENTENCES
