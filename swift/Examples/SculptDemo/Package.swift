// swift-tools-version:6.0
//
// SculptDemo: a command-line "sculpting app" that depends on PAMesh exactly
// as an app does (swift/README.md, "Depending on PAMesh"): by path, with the
// package name spelt out, and the product by that name.
import PackageDescription

let package = Package(
    name: "SculptDemo",
    platforms: [.macOS(.v13), .iOS(.v16)],
    dependencies: [
        .package(name: "PAMesh", path: "../.."),
    ],
    targets: [
        .executableTarget(
            name: "SculptDemo",
            dependencies: [.product(name: "PAMesh", package: "PAMesh")],
            path: "Sources/SculptDemo"
        ),
    ]
)
