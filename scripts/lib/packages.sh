# The Debian packages slamnav builds against (the host's, and the arm64 sysroot's of
# scripts/cross-build) and the tools it builds, tests and debugs with on the host, and how to run
# a command as root. Sourced by scripts/setup, scripts/cross-build and scripts/lcm-route.
slamnav_libraries=(
  liblcm-dev libglib2.0-dev
  libeigen3-dev libspdlog-dev libyaml-cpp-dev libcli11-dev zlib1g-dev libpng-dev nlohmann-json3-dev
  libpcl-dev libopencv-dev libopencv-contrib-dev libceres-dev libwebsocketpp-dev libasio-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
slamnav_host_tools=(
  build-essential cmake pkg-config git unzip
  liblcm-bin liblcm-java default-jdk-headless libjchart2d-java
  iproute2 clang-format chromium clang libclang-rt-14-dev curl
)

# Runs a command as root: through sudo unless this is root already.
as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# Installs those of the given packages that are not installed yet.
install_missing_packages() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "installing ${missing[*]}"
  as_root apt-get update -q
  # --no-install-recommends: libpcl-dev alone would otherwise pull ~500 packages.
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
    "${missing[@]}"
}
