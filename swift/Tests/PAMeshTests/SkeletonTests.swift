// The line skeleton of the junction fixture (Figure 4d).
import XCTest
import PAMesh

final class SkeletonTests: XCTestCase {
    func testJunctionSkeleton() throws {
        let loopsPerBranch = 3
        let mesh = try Mesh.junction(arcVertices: 3, loopsPerBranch: loopsPerBranch)
        let kinds = try mesh.skeletonNodeKinds()
        let nodes = try mesh.skeletonNodes()
        let arcs = try mesh.skeletonArcs()
        let counts = try mesh.counts
        XCTAssertEqual(kinds.count, nodes.count)
        XCTAssertEqual(kinds.count, counts.skeletonNodes)
        XCTAssertEqual(arcs.count, counts.skeletonArcs)
        XCTAssertEqual(arcs.count, counts.regions, "one arc per region")

        let degree = nodeDegrees(arcs, nodeCount: kinds.count)
        let junctions = kinds.indices.filter { kinds[$0] == .junction }
        XCTAssertEqual(junctions.count, 1, "kinds: \(kinds)")
        if let j = junctions.first {
            XCTAssertEqual(degree[j], 3, "the junction joins three branches")
        }

        let poleNodes = kinds.indices.filter { kinds[$0] == .pole }
        XCTAssertEqual(poleNodes.count, 3)
        for p in poleNodes {
            XCTAssertEqual(degree[p], 1, "pole node \(p) is a leaf")
        }
        // Every other node is a simple rib loop inside a branch.
        for i in kinds.indices where kinds[i] == .loop {
            XCTAssertEqual(degree[i], 2, "loop node \(i)")
        }
        // Rib loops come first, then poles in ascending vertex order, each
        // pole node sitting on its pole.
        XCTAssertEqual(poleNodes, Array(counts.ribLoops..<kinds.count))
        let positions = try mesh.positions()
        let poles = try mesh.poles()
        XCTAssertEqual(poles.count, 3)
        for (node, pole) in zip(poleNodes, poles) {
            XCTAssertLessThan(simdLength(nodes[node] - positions[Int(pole)]), 1e-12)
        }
        let vertexNodes = try mesh.vertexNodes()
        for (node, pole) in zip(poleNodes, poles) {
            XCTAssertEqual(Int(vertexNodes[Int(pole)]), node)
        }

        // The skeleton is a tree (a sphere's), connected: nodes = arcs + 1,
        // and walking from the junction reaches every node.
        XCTAssertEqual(kinds.count, arcs.count + 1)
        var adjacency = [[Int]](repeating: [], count: kinds.count)
        for arc in arcs {
            adjacency[Int(arc.node0)].append(Int(arc.node1))
            adjacency[Int(arc.node1)].append(Int(arc.node0))
        }
        var seen = Set([junctions.first ?? 0])
        var stack = Array(seen)
        while let n = stack.popLast() {
            for m in adjacency[n] where seen.insert(m).inserted { stack.append(m) }
        }
        XCTAssertEqual(seen.count, kinds.count)
        // Three polar caps; every other region is a ring, and each branch
        // has at least loopsPerBranch rib loops of its own.
        XCTAssertEqual(counts.polarRegions, 3)
        XCTAssertEqual(counts.annularRegions, counts.regions - 3)
        XCTAssertGreaterThanOrEqual(kinds.filter { $0 == .loop }.count, 3 * (loopsPerBranch - 1))
        // A branch's rib loops have 2 * (arcVertices + 1) vertices.
        var owned = [Int](repeating: 0, count: kinds.count)
        for node in vertexNodes { owned[Int(node)] += 1 }
        for i in kinds.indices where kinds[i] == .loop {
            XCTAssertEqual(owned[i], 2 * (3 + 1), "loop node \(i)")
        }
    }
}
