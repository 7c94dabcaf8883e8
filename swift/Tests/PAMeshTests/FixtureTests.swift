// The generated fixtures: their counts, labels and derived structure, and
// the ways a mesh can be made (arrays, files, clone).
import Foundation
import XCTest
import PAMesh

final class FixtureTests: XCTestCase {
    func testCapsuleCountsAndLabels() throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
        let c = try mesh.counts
        XCTAssertEqual(c.vertices, 4 * 8 + 2)
        XCTAssertEqual(c.triangles, 2 * 8)
        XCTAssertEqual(c.quads, 3 * 8)
        XCTAssertEqual(c.faces, c.triangles + c.quads)
        XCTAssertEqual(c.edges, c.vertices + c.faces - 2, "Euler characteristic of a sphere")
        XCTAssertEqual(c.ribEdges, 4 * 8)
        XCTAssertEqual(c.spineEdges, c.edges - c.ribEdges)
        XCTAssertEqual(c.poles, 2)
        XCTAssertEqual(c.ribLoops, 4)
        XCTAssertEqual(c.polarRegions, 2)
        XCTAssertEqual(c.annularRegions, 3)
        XCTAssertEqual(c.regions, 5)
        XCTAssertEqual(c.coregions, 8, "one co-region per column between two spines")
        XCTAssertEqual(c.skeletonNodes, 4 + 2)
        XCTAssertEqual(c.skeletonArcs, c.regions)
        XCTAssertNil(try mesh.validate())

        let positions = try mesh.positions()
        let faces = try mesh.faces()
        let edges = try mesh.edges()
        let kinds = try mesh.edgeKinds()
        XCTAssertEqual(positions.count, c.vertices)
        XCTAssertEqual(faces.count, c.faces)
        XCTAssertEqual(faces.filter { $0.count == 3 }.count, c.triangles)
        XCTAssertEqual(faces.filter { $0.count == 4 }.count, c.quads)
        XCTAssertTrue(faces.allSatisfy { $0.allSatisfy { Int($0) < c.vertices } })
        XCTAssertEqual(edges.count, c.edges)
        XCTAssertEqual(kinds.filter { $0 == .rib }.count, c.ribEdges)

        // Only spines touch a pole (§3), and the poles lie on the z axis.
        let poles = try mesh.poles()
        XCTAssertEqual(poles.count, 2)
        XCTAssertEqual(poles, poles.sorted())
        for (edge, kind) in zip(edges, kinds) where poles.contains(edge.v0) || poles.contains(edge.v1) {
            XCTAssertEqual(kind, .spine)
        }
        for pole in poles {
            XCTAssertEqual(positions[Int(pole)].x, 0, accuracy: 1e-12)
            XCTAssertEqual(positions[Int(pole)].y, 0, accuracy: 1e-12)
        }
        XCTAssertEqual(abs(positions[Int(poles[0])].z - positions[Int(poles[1])].z), 4, accuracy: 1e-9)

        // Triangles are in polar regions, quads in annular ones.
        let faceRegions = try mesh.faceRegions()
        let regionKinds = try mesh.regionKinds()
        XCTAssertEqual(regionKinds.count, c.regions)
        for (face, region) in zip(faces, faceRegions) {
            XCTAssertEqual(regionKinds[Int(region)], face.count == 3 ? .polar : .annular)
        }
        XCTAssertEqual(Set(try mesh.faceCoregions()).count, c.coregions)
        let ribLoops = try mesh.edgeRibLoops()
        for (kind, loop) in zip(kinds, ribLoops) {
            XCTAssertEqual(loop == nil, kind == .spine)
        }
        XCTAssertEqual(try mesh.kind(ofEdge: 0), kinds[0])
        XCTAssertEqual(try XCTUnwrap(mesh.edge(between: edges[5].v0, and: edges[5].v1)), 5)
        XCTAssertEqual(try XCTUnwrap(mesh.edge(between: edges[5].v1, and: edges[5].v0)), 5)
    }

    func testCapsuleSkeletonIsAPath() throws {
        let mesh = try Mesh.capsule(ribLoops: 5, spines: 6)
        let kinds = try mesh.skeletonNodeKinds()
        let arcs = try mesh.skeletonArcs()
        XCTAssertEqual(kinds, [NodeKind](repeating: .loop, count: 5) + [.pole, .pole])
        XCTAssertEqual(arcs.count, 6)
        XCTAssertEqual(nodeDegrees(arcs, nodeCount: kinds.count).sorted(), [1, 1, 2, 2, 2, 2, 2])
        for arc in arcs { XCTAssertLessThan(arc.node0, arc.node1) }
        let vertexNodes = try mesh.vertexNodes()
        XCTAssertEqual(vertexNodes.count, 5 * 6 + 2)
        // Each rib-loop node owns `spines` vertices; each pole node one.
        var owned = [Int](repeating: 0, count: kinds.count)
        for node in vertexNodes { owned[Int(node)] += 1 }
        XCTAssertEqual(owned, [6, 6, 6, 6, 6, 1, 1])
        // A node sits at the barycentre of its vertices.
        let positions = try mesh.positions()
        let nodes = try mesh.skeletonNodes()
        var sums = [SIMD3<Double>](repeating: .zero, count: kinds.count)
        for (v, node) in vertexNodes.enumerated() { sums[Int(node)] += positions[v] }
        for i in 0..<kinds.count {
            let centre = sums[i] / Double(owned[i])
            XCTAssertLessThan(simdLength(nodes[i] - centre), 1e-12, "node \(i)")
        }
    }

    func testTorusSkeletonIsACycle() throws {
        for (ribsAroundTube, loops) in [(true, 12), (false, 5)] {
            let mesh = try Mesh.torus(majorSegments: 12, minorSegments: 5, ribsAroundTube: ribsAroundTube)
            XCTAssertNil(try mesh.validate())
            let c = try mesh.counts
            XCTAssertEqual(c.vertices, 60)
            XCTAssertEqual(c.quads, 60)
            XCTAssertEqual(c.triangles, 0)
            XCTAssertEqual(c.edges, 120, "Euler characteristic of a torus")
            XCTAssertEqual(c.poles, 0)
            XCTAssertEqual(c.ribLoops, loops)
            XCTAssertEqual(c.annularRegions, loops)
            let kinds = try mesh.skeletonNodeKinds()
            XCTAssertEqual(kinds, [NodeKind](repeating: .loop, count: loops))
            let arcs = try mesh.skeletonArcs()
            XCTAssertEqual(arcs.count, loops)
            XCTAssertEqual(nodeDegrees(arcs, nodeCount: loops), [Int](repeating: 2, count: loops))
        }
    }

    func testOctahedronPolesOnTheirAxis() throws {
        for axis in Axis.allCases {
            let mesh = try Mesh.octahedron(size: 1.5, poleAxis: axis)
            XCTAssertNil(try mesh.validate())
            let c = try mesh.counts
            XCTAssertEqual(c.vertices, 6)
            XCTAssertEqual(c.triangles, 8)
            XCTAssertEqual(c.quads, 0)
            XCTAssertEqual(c.polarRegions, 2)
            XCTAssertEqual(c.ribLoops, 1)
            XCTAssertEqual(try mesh.skeletonNodeKinds(), [.loop, .pole, .pole])
            let positions = try mesh.positions()
            let a = Int(axis.rawValue)
            for pole in try mesh.poles() {
                let p = positions[Int(pole)]
                for k in 0..<3 {
                    XCTAssertEqual(abs(p[k]), k == a ? 1.5 : 0, accuracy: 1e-12, "axis \(axis), pole \(pole)")
                }
            }
        }
    }

    func testJunctionIsValid() throws {
        let mesh = try Mesh.junction(arcVertices: 3, loopsPerBranch: 3)
        XCTAssertNil(try mesh.validate())
        let c = try mesh.counts
        XCTAssertEqual(c.poles, 3)
        XCTAssertEqual(c.polarRegions, 3)
        XCTAssertEqual(c.edges, c.vertices + c.faces - 2, "a sphere")
        XCTAssertEqual(c.skeletonNodes, try mesh.skeletonNodes().count)
    }

    func testPolygonArraysRoundTrip() throws {
        let capsule = try Mesh.capsule(ribLoops: 3, spines: 5)
        let positions = try capsule.positions()
        let faces = try capsule.faces()
        let mesh = try Mesh(positions: positions, faces: faces)
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.counts, try capsule.counts)
        XCTAssertEqual(bits(try mesh.positions()), bits(positions))
        XCTAssertEqual(try mesh.faces(), faces)
    }

    func testTorusArraysNeedASeed() throws {
        let torus = try Mesh.torus(majorSegments: 8, minorSegments: 4)
        let positions = try torus.positions()
        let faces = try torus.faces()
        let error = assertPAMError(try Mesh(positions: positions, faces: faces))
        XCTAssertEqual(error?.status, .ambiguousLabelling)
        XCTAssertFalse(error?.message.isEmpty ?? true)

        let face = faces[0]
        let ribSeed = try Mesh(positions: positions, faces: faces, seed: LabelSeed(face[0], face[1], kind: .rib))
        let spineSeed = try Mesh(positions: positions, faces: faces, seed: LabelSeed(face[0], face[1], kind: .spine))
        XCTAssertNil(try ribSeed.validate())
        XCTAssertNil(try spineSeed.validate())
        let edge = try XCTUnwrap(ribSeed.edge(between: face[0], and: face[1]))
        XCTAssertEqual(try ribSeed.kind(ofEdge: edge), .rib)
        XCTAssertEqual(try spineSeed.kind(ofEdge: try XCTUnwrap(spineSeed.edge(between: face[0], and: face[1]))), .spine)
        // The two seeds pick the two labellings: 8 or 4 rib loops.
        XCTAssertEqual(Set([try ribSeed.counts.ribLoops, try spineSeed.counts.ribLoops]), [8, 4])
    }

    func testCloneIsIndependent() throws {
        let mesh = try Mesh.capsule()
        try mesh.setPositions([SIMD3(9, 9, 9)], ofVertices: [0])
        let copy = try mesh.clone()
        XCTAssertEqual(try MeshState(copy), try MeshState(mesh))
        XCTAssertEqual(try copy.journalInfo.undoSteps, 0)
        XCTAssertEqual(assertPAMError(try copy.undo())?.status, .nothingToUndo)
        try copy.setPositions([SIMD3(-9, 9, 9)], ofVertices: [1])
        XCTAssertNotEqual(try copy.positions()[1], try mesh.positions()[1])
        XCTAssertEqual(try mesh.positions()[0], SIMD3(9, 9, 9))
    }

    func testSaveAndLoadFiles() throws {
        let dir = try temporaryDirectory(self)
        let mesh = try Mesh.capsule(ribLoops: 3, spines: 6)
        let positions = try mesh.positions()
        for ext in ["obj", "off", "ply"] {
            let path = dir.appendingPathComponent("capsule.\(ext)")
            try mesh.save(to: path)
            let loaded = try Mesh(contentsOf: path)
            XCTAssertEqual(try loaded.counts, try mesh.counts, ext)
            XCTAssertNil(try loaded.validate(), ext)
            let back = try loaded.positions()
            XCTAssertEqual(back.count, positions.count)
            for (p, q) in zip(back, positions) {
                XCTAssertLessThan(simdLength(p - q), 1e-5, ext)
            }
        }
        let missing = dir.appendingPathComponent("missing.obj")
        let error = assertPAMError(try Mesh(contentsOf: missing))
        XCTAssertEqual(error?.status, .io)
        XCTAssertFalse(error?.message.isEmpty ?? true)
        XCTAssertEqual(assertPAMError(try mesh.save(to: dir.appendingPathComponent("no/such/dir.obj")))?.status,
                       .io)
    }

    func testLoadReplacesTheMeshAndUndoes() throws {
        let dir = try temporaryDirectory(self)
        let path = dir.appendingPathComponent("capsule.obj")
        let capsule = try Mesh.capsule(ribLoops: 3, spines: 6)
        try capsule.save(to: path)

        let mesh = try Mesh.octahedron()
        let before = try MeshState(mesh)
        try mesh.load(contentsOf: path)
        XCTAssertEqual(try mesh.counts, try capsule.counts)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 1)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), before)
        try mesh.redo()
        XCTAssertEqual(try mesh.counts, try capsule.counts)

        // A failed load changes nothing.
        let state = try MeshState(mesh)
        XCTAssertEqual(assertPAMError(try mesh.load(contentsOf: dir.appendingPathComponent("none.obj")))?.status,
                       .io)
        XCTAssertEqual(try MeshState(mesh), state)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 1)
    }

    func testExportGLTF() throws {
        let dir = try temporaryDirectory(self)
        let mesh = try Mesh.junction()
        let glb = dir.appendingPathComponent("junction.glb")
        try mesh.exportGLTF(to: glb)
        let binary = try Data(contentsOf: glb)
        XCTAssertEqual(Array(binary.prefix(4)), Array("glTF".utf8), "GLB magic")

        let gltf = dir.appendingPathComponent("junction.gltf")
        try mesh.exportGLTF(to: gltf, regionColors: false)
        let text = try String(contentsOf: gltf, encoding: .utf8)
        XCTAssertTrue(text.contains("\"asset\""))
        XCTAssertFalse(text.contains("COLOR_0"), "region colours were switched off")
        try mesh.exportGLTF(to: gltf, regionColors: true)
        XCTAssertTrue(try String(contentsOf: gltf, encoding: .utf8).contains("COLOR_0"))

        XCTAssertEqual(assertPAMError(try mesh.exportGLTF(to: dir.appendingPathComponent("x/y.glb")))?.status,
                       .io)
    }

    func testVersion() {
        XCTAssertFalse(Mesh.libraryVersion.isEmpty)
        XCTAssertEqual(Mesh.libraryVersion.split(separator: ".").count, 3)
        XCTAssertGreaterThan(Mesh.libraryVersionNumber, 0)
    }
}

func simdLength(_ v: SIMD3<Double>) -> Double { (v * v).sum().squareRoot() }
