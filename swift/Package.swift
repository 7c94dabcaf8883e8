// swift-tools-version:6.0
//
// The Swift package over pamesh's C ABI (include/pam.h). Tools version 6.0:
// the Swift 6 language mode, with complete concurrency checking.
//
// SwiftPM does not drive the CMake build, so CPAMesh is a system library: its
// compiler and linker flags come from the pkg-config file `pamesh`, which
// SwiftPM reads itself (no pkg-config program is needed). An install into a
// standard prefix (/usr/local, /usr) is found without PKG_CONFIG_PATH; a
// CMake build tree writes <build>/pkgconfig/pamesh.pc (swift/test.sh points
// PKG_CONFIG_PATH at it). See README.md, "Depending on PAMesh".
//
// An app depends on this folder by path with the package name spelt out
// (SwiftPM names a path dependency after its folder, `swift`, otherwise):
//
//     .package(name: "PAMesh", path: "../pamesh/swift"),
//     ... .product(name: "PAMesh", package: "PAMesh")
import PackageDescription

let package = Package(
    name: "PAMesh",
    platforms: [.macOS(.v13), .iOS(.v16)],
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
