#!/usr/bin/env python3
"""The GUID prefix DDS Security gives a participant, and a subject that makes it sort first or last.

With security, both vendors derive a participant's GUID prefix from its certificate: a 1 bit, then
the first 47 bits of the SHA-256 of the subject name's DER (DDS Security 1.1, 9.3.3). Of two
participants the one with the smaller GUID begins the handshake and picks the key agreement:
Cyclone DDS 0.10 picks ECDH, which Fast DDS 2.9 takes; Fast DDS 2.9 always picks DH+MODP-2048-256,
whose public key Cyclone 0.10 cannot read. So a cross-vendor pair authenticates only when the
Cyclone DDS side sorts first, and make-test-pki.sh issues each daemon identity a subject that
sorts first (Cyclone DDS daemon) or last (Fast DDS daemon) against every other identity.

  participant_guid.py prefix CERT.pem...          the 6-byte prefix of each, in hex
  participant_guid.py unit first|last O CN        an OU value: /O=O/OU=value/CN=CN sorts first|last
"""
import hashlib
import subprocess
import sys


def der_length(n):
    if n < 0x80:
        return bytes([n])
    body = n.to_bytes((n.bit_length() + 7) // 8, "big")
    return bytes([0x80 | len(body)]) + body


def tlv(tag, content):
    return bytes([tag]) + der_length(len(content)) + content


def name_der(attributes):
    """The DER of an X.509 Name of (OID bytes, text) pairs, each a UTF8String as openssl writes."""
    rdns = b"".join(tlv(0x31, tlv(0x30, tlv(0x06, oid) + tlv(0x0C, text.encode()))) for oid, text in attributes)
    return tlv(0x30, rdns)


ORGANIZATION, UNIT, COMMON_NAME = bytes([0x55, 0x04, 0x0A]), bytes([0x55, 0x04, 0x0B]), bytes([0x55, 0x04, 0x03])


def prefix_of_name(der):
    md = hashlib.sha256(der).digest()
    bits = int.from_bytes(md[:6], "big") >> 1  # the first 47 bits
    return ((1 << 47) | bits).to_bytes(6, "big")


def read_element(data, i):
    """(start of content, end) of the DER element at i."""
    length = data[i + 1]
    i += 2
    if length & 0x80:
        count = length & 0x7F
        length = int.from_bytes(data[i:i + count], "big")
        i += count
    return i, i + length


def subject_der(cert_path):
    der = subprocess.run(["openssl", "x509", "-in", cert_path, "-outform", "DER"], check=True,
                         capture_output=True).stdout
    tbs, _ = read_element(der, 0)        # Certificate: SEQUENCE
    i, _ = read_element(der, tbs)        # tbsCertificate: SEQUENCE
    fields = []
    while len(fields) < 6:
        _, end = read_element(der, i)
        fields.append(der[i:end])
        i = end
    # [0] version (v3), serialNumber, signature, issuer, validity, subject
    return fields[5] if fields[0][0] == 0xA0 else fields[4]


def unit_value(order, organization, common_name):
    # 15 bits at the extreme: another identity ties or passes it with probability 2^-15.
    for n in range(1 << 22):
        unit = f"guid-{order}-{n}"
        prefix = prefix_of_name(name_der([(ORGANIZATION, organization), (UNIT, unit), (COMMON_NAME, common_name)]))
        if (order == "first" and prefix[:2] == b"\x80\x00") or (order == "last" and prefix[:2] == b"\xff\xff"):
            return unit
    raise SystemExit("participant_guid.py: no unit value found")


def main(argv):
    if len(argv) >= 3 and argv[1] == "prefix":
        for path in argv[2:]:
            print(prefix_of_name(subject_der(path)).hex(), path)
        return 0
    if len(argv) == 5 and argv[1] == "unit" and argv[2] in ("first", "last"):
        print(unit_value(argv[2], argv[3], argv[4]))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
