"""GPS input a truck can trust: fix qualities, RMC void status, GST age, and a fuzz of
at least 100,000 generated sentences and byte streams (valid checksums among them)."""

from functools import reduce

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fleet.hardware.nmea import TRUSTED_QUALITIES, NmeaReader, sentences

DATUM = (42.3601, -71.0942, 10.0)
FUZZ_SENTENCES = 100_000
PER_EXAMPLE = 50
EXAMPLES = FUZZ_SENTENCES // PER_EXAMPLE
FUZZ = settings(
    max_examples=EXAMPLES,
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
UNTRUSTED = st.sampled_from(["0", "3", "6", "7", "8", "9", "", "-1", "01x", "1.5", "nan"])


@st.composite
def untrusted_gga(draw):
    """A well-formed, checksummed GGA whose fix quality must give no fix."""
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
    """Untrusted GGAs among any other sentences and bytes: nothing raises, no fix comes out."""
    data = b"".join(stream)
    reader = NmeaReader(DATUM)
    fixes = [f for i in range(0, len(data), chunk) for f in reader.feed(data[i : i + chunk])]
    assert fixes == [] and reader.counts["fixes"] == 0
    test_fuzz_no_exception_and_no_fix_from_sentences_that_give_none.fed += len(stream)


test_fuzz_no_exception_and_no_fix_from_sentences_that_give_none.fed = 0


@settings(FUZZ)
@given(st.lists(any_sentence(), min_size=PER_EXAMPLE, max_size=PER_EXAMPLE), st.integers(1, 64))
def test_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes(stream, chunk):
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
    test_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes.fed += len(stream)


test_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes.fed = 0


def test_the_fuzz_fed_at_least_100k_sentences():
    """Runs after the two fuzz tests (file order): their generated sentences are counted."""
    fed = (
        test_fuzz_no_exception_and_no_fix_from_sentences_that_give_none.fed
        + test_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes.fed
    )
    if fed == 0:  # run alone: run the fuzz here
        test_fuzz_no_exception_and_no_fix_from_sentences_that_give_none()
        test_fuzz_any_stream_in_any_chunks_gives_the_same_sane_fixes()
        return test_the_fuzz_fed_at_least_100k_sentences()
    assert fed >= 2 * FUZZ_SENTENCES
