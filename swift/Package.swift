// swift-tools-version:5.9
//
// The Swift package over pamesh's C ABI (include/pam.h).
//
// SwiftPM does not drive the CMake build, so CPAMesh is a system library: its
// compiler and linker flags come from the pkg-config file `pamesh`. The CMake
// build writes one for its build tree (<build>/pkgconfig/pamesh.pc) and the
// install step writes one for the installed library; point PKG_CONFIG_PATH at
// either (swift/test.sh does this for a build tree).
import PackageDescription

let package = Package(
    name: "PAMesh",
    products: [
        .library(name: "PAMesh", targets: ["PAMesh"]),
    ],
    targets: [
        // The C header as a Clang module; links libpamesh.
        .systemLibrary(
            name: "CPAMesh",
            path: "Sources/CPAMesh",
            pkgConfig: "pamesh"
        ),
        // The Swift API: classes, errors and value types over CPAMesh.
        .target(
            name: "PAMesh",
            dependencies: ["CPAMesh"],
            path: "Sources/PAMesh"
        ),
        .testTarget(
            name: "PAMeshTests",
            dependencies: ["PAMesh"],
            path: "Tests/PAMeshTests"
        ),
    ]
)
