# Obscura's render tests on any runner: obscura-render with lavapipe (Vulkan on the CPU) and the
# CMake package, on Debian 12 with only the runtime packages of tools/runtime-packages.txt.
#   docker build -t obscura .
#   docker run --rm -v "$PWD:/work" -w /work obscura \
#     obscura-render --suite my-tests --out-dir out --junit out/junit.xml --html out/report
# docs/render-tests.md ("The CMake package and the container") says more.

# The build: the "# build" section of tools/packages.txt, and git for --version's revision.
FROM debian:12 AS build
COPY tools/packages.txt tools/install-packages.sh /src/tools/
RUN sed -n '/^# build$/,/^# tests$/p' /src/tools/packages.txt > /tmp/build-packages.txt \
 && echo git >> /tmp/build-packages.txt \
 && bash /src/tools/install-packages.sh /tmp/build-packages.txt \
 && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DOBSCURA_BUILD_TESTS=OFF -DOBSCURA_BUILD_VIEWER=OFF \
 && cmake --build /build -j"$(nproc)" \
 && cmake --install /build --prefix /opt/obscura --strip

# The image: obscura-render and the CMake package (find_package(Obscura) with
# CMAKE_PREFIX_PATH=/usr/local, once a derived image adds cmake), nothing that only builds.
FROM debian:12
COPY tools/runtime-packages.txt tools/install-packages.sh /tmp/obscura/
RUN bash /tmp/obscura/install-packages.sh /tmp/obscura/runtime-packages.txt \
 && rm -rf /var/lib/apt/lists/* /tmp/obscura
COPY --from=build /opt/obscura/bin/obscura-render /usr/local/bin/
COPY --from=build /opt/obscura/lib/cmake/Obscura /usr/local/lib/cmake/Obscura
# The image's own check: the program starts and finds lavapipe.
RUN obscura-render --version
CMD ["obscura-render", "--help"]
