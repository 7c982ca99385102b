# ClusterFuzzLite / OSS-Fuzz build image for celldda's fuzz targets (fuzz/). The oracle needs
# CGAL with GMP's C++ classes and MPFR; CMake comes from pip because the base image's may be
# older than the 3.20 the project asks for.
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && \
    apt-get install -y --no-install-recommends ninja-build zip libcgal-dev libgmp-dev libmpfr-dev libboost-dev && \
    pip3 install --no-cache-dir "cmake>=3.25"
COPY . $SRC/celldda
WORKDIR $SRC/celldda
COPY .clusterfuzzlite/build.sh $SRC/
