#!/usr/bin/env bash
# Makes a test PKI for placegraph's DDS Security: one CA (identity CA and permissions CA alike),
# signed governance, and one identity directory per participant, each holding what
# `--security DIR` loads (identity_ca.pem, identity.pem, identity_key.pem, permissions_ca.pem,
# governance.p7s, permissions.p7s):
#   OUT_DIR/daemon/            placegraphd: publishes acks, rejects, map events, replies
#   OUT_DIR/operator/          the CLI: the query services (requests out, replies in)
#   OUT_DIR/robots/<robot_id>/ a robot: the ingest topics, in the partition named after its id
#   OUT_DIR/daemon-cyclonedds/ the same for a Cyclone DDS placegraphd (see "Handshakes" below)
# Usage: make-test-pki.sh OUT_DIR [robot ids...]   (default robots: robot-1 robot-2 robot-3)
#        make-test-pki.sh OUT_DIR --revoke ROBOT_ID
# Re-running it over an existing OUT_DIR keeps the CA and adds (or re-signs) the identities given,
# which is how an operator issues a robot's certificate (README "DDS Security"). --revoke adds the
# robot's certificate to the CA's revocation list (OUT_DIR/ca/crl.pem) and copies the list into
# every identity directory (identity_crl.pem), which both vendors then check at authentication.
#
# Handshakes: of two participants the one whose GUID sorts first begins the handshake, and a GUID
# comes from the certificate's subject. Fast DDS 2.9 as the initiator offers a Diffie-Hellman key
# Cyclone DDS 0.10 cannot read ("Failed to convert octet sequence to ASN1 integer"), so across
# vendors the Cyclone DDS side must sort first: each daemon identity gets a subject unit chosen
# (deploy/security/participant_guid.py) to sort last (Fast DDS daemon) or first (Cyclone DDS).
set -euo pipefail

if [ $# -lt 1 ]; then
  echo "usage: $0 OUT_DIR [robot ids...] | $0 OUT_DIR --revoke ROBOT_ID" >&2
  exit 2
fi
out=$1
shift
revoke=""
if [ "${1:-}" = --revoke ]; then
  [ $# -eq 2 ] || { echo "usage: $0 OUT_DIR --revoke ROBOT_ID" >&2; exit 2; }
  revoke=$2
  set --
fi
robots=("$@")
[ -n "$revoke" ] || [ ${#robots[@]} -gt 0 ] || robots=(robot-1 robot-2 robot-3)
mkdir -p "$out"
out=$(cd "$out" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
days=3650
# Fast DDS compares subjects in RFC 2253 order (most specific first), Cyclone as a set.
subject_of() { echo "CN=$1${2:+,OU=$2},O=placegraph"; }

# ---- the CA (kept when present, so identities issued earlier stay valid)
ca_key="$out/ca/ca_key.pem"
ca_cert="$out/ca/ca.pem"
if [ ! -f "$ca_cert" ]; then
  mkdir -p "$out/ca"
  openssl ecparam -name prime256v1 -genkey -noout -out "$ca_key" 2>/dev/null
  openssl req -new -x509 -key "$ca_key" -out "$ca_cert" -days "$days" -sha256 \
    -subj "/O=placegraph/CN=placegraph test CA" 2>/dev/null
fi

# ---- revocation: openssl's CA database, its list signed by the identity CA
crl="$out/ca/crl.pem"
ca_database() {
  touch "$out/ca/index.txt"
  [ -f "$out/ca/crlnumber" ] || echo 01 >"$out/ca/crlnumber"
  cat >"$out/ca/ca.cnf" <<EOF
[ca]
default_ca = placegraph_ca
[placegraph_ca]
database = $out/ca/index.txt
crlnumber = $out/ca/crlnumber
certificate = $ca_cert
private_key = $ca_key
default_md = sha256
default_crl_days = $days
EOF
}
if [ -n "$revoke" ]; then
  cert="$out/robots/$revoke/identity.pem"
  [ -f "$cert" ] || { echo "$0: no robot identity $out/robots/$revoke" >&2; exit 2; }
  ca_database
  openssl ca -config "$out/ca/ca.cnf" -revoke "$cert" 2>/dev/null
  openssl ca -config "$out/ca/ca.cnf" -gencrl -out "$crl" 2>/dev/null
  for dir in "$out"/daemon* "$out/operator" "$out"/robots/*; do
    [ -d "$dir" ] && cp "$crl" "$dir/identity_crl.pem"
  done
  echo "make-test-pki: revoked robot $revoke ($crl, copied to every identity as identity_crl.pem)"
  exit 0
fi

sign() {  # sign IN.xml OUT.p7s: S/MIME, signed by the permissions CA (text, not detached)
  openssl smime -sign -in "$1" -text -out "$2" -signer "$ca_cert" -inkey "$ca_key" 2>/dev/null
}

# ---- governance: authentication, access control and AES-GCM encryption on every placegraph topic
gov_xml="$out/ca/governance.xml"
cat >"$gov_xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>placegraph/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
sign "$gov_xml" "$out/ca/governance.p7s"

# Domains 0..230: Cyclone refuses a governance naming a higher id (DDS maps at most 232 to ports).
# Topic lists, with a wildcard for the version so new versioned topics stay covered.
ingest_topics="keyframes detections scans loop_closures edge_states category_vectors"
topics_xml() {  # topics_xml SUFFIX...: <topic>placegraph/*/SUFFIX</topic> each
  local t
  echo "<topics>"
  for t in "$@"; do echo "  <topic>placegraph/*/$t</topic>"; done
  echo "</topics>"
}
rule() {  # rule publish|subscribe TOPICS_XML [PARTITION]
  echo "<$1>"
  echo "$2"
  [ -z "${3:-}" ] || echo "<partitions><partition>$3</partition></partitions>"
  echo "</$1>"
}

grant_xml() {  # grant_xml NAME RULES_XML [UNIT]
  local not_before not_after
  not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>$(subject_of "$1" "${3:-}")</subject_name>
      <validity><not_before>${not_before}</not_before><not_after>${not_after}</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
$2
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

identity() {  # identity DIR NAME RULES_XML [UNIT]: key, certificate, signed permissions, shared files
  local dir=$1 name=$2 unit=${4:-}
  mkdir -p "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/identity_key.pem" 2>/dev/null
  openssl req -new -key "$dir/identity_key.pem" -out "$dir/identity.csr" \
    -subj "/O=placegraph${unit:+/OU=$unit}/CN=$name" 2>/dev/null
  openssl x509 -req -in "$dir/identity.csr" -CA "$ca_cert" -CAkey "$ca_key" -CAcreateserial \
    -out "$dir/identity.pem" -days "$days" -sha256 2>/dev/null
  rm -f "$dir/identity.csr"
  grant_xml "$name" "$3" "$unit" >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  cp "$ca_cert" "$dir/identity_ca.pem"
  cp "$ca_cert" "$dir/permissions_ca.pem"
  cp "$out/ca/governance.p7s" "$dir/governance.p7s"
  if [ -f "$crl" ]; then cp "$crl" "$dir/identity_crl.pem"; else rm -f "$dir/identity_crl.pem"; fi
}

# The daemon reads the ingest topics in every partition ("*": each robot writes in its own) and
# the requests; it alone writes acks, rejects, map events and replies.
# shellcheck disable=SC2086
daemon_rules="$(
  rule subscribe "$(topics_xml $ingest_topics)" '*'
  rule subscribe "$(topics_xml request)"
  rule publish "$(topics_xml acks rejects map_events reply)")"
identity "$out/daemon" daemon "$daemon_rules" "$(python3 "$here/participant_guid.py" unit last placegraph daemon)"
identity "$out/daemon-cyclonedds" daemon "$daemon_rules" "$(python3 "$here/participant_guid.py" unit first placegraph daemon)"
# The operator (CLI) calls every query service; it may read the fleet's feedback and map
# events (the client library subscribes to acks and rejects) but write nothing robots or the
# daemon would take.
identity "$out/operator" operator "$(
  rule publish "$(topics_xml request)"
  rule subscribe "$(topics_xml reply acks rejects map_events)")"
for robot in "${robots[@]}"; do
  case "$robot" in
    daemon|operator|ca|*/*|*\**|*\?*|'') echo "$0: '$robot' cannot be a robot id here" >&2; exit 2 ;;
  esac
  # shellcheck disable=SC2086
  identity "$out/robots/$robot" "$robot" "$(
    rule publish "$(topics_xml $ingest_topics)" "$robot"
    rule subscribe "$(topics_xml acks rejects map_events reply)")"
done
# Every other identity must sort between the two daemons' (a 2^-15 chance each that one does not).
prefix_of() { python3 "$here/participant_guid.py" prefix "$1/identity.pem" | cut -d' ' -f1; }
first=$(prefix_of "$out/daemon-cyclonedds") last=$(prefix_of "$out/daemon")
for dir in "$out/operator" "${robots[@]/#/$out/robots/}"; do
  prefix=$(prefix_of "$dir")
  if [[ ! "$prefix" > "$first" || ! "$prefix" < "$last" ]]; then
    echo "$0: $dir: GUID prefix $prefix does not sort between the daemons' ($first, $last), so it" \
      "cannot authenticate with a daemon of the other vendor" >&2
  fi
done
echo "make-test-pki: CA, two daemons, operator and ${#robots[@]} robot identities in $out"
