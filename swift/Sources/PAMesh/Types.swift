// Value types the Mesh API returns: element kinds, counts, pairs of ids.
import CPAMesh

/// §3: rib edges bound regions; spine edges run in the generator direction.
public enum EdgeKind: UInt8, Sendable, CaseIterable, CustomStringConvertible {
    case rib = 0
    case spine = 1
    public var description: String { self == .rib ? "rib" : "spine" }
}

/// A polar region is a fan of triangles around a pole; an annular region a ring of quads.
public enum RegionKind: UInt8, Sendable, CaseIterable, CustomStringConvertible {
    case polar = 0
    case annular = 1
    public var description: String { self == .polar ? "polar" : "annular" }
}

/// A skeleton node is a pole, a simple rib loop, or a complex rib loop where
/// three or more regions meet (a junction).
public enum NodeKind: UInt8, Sendable, CaseIterable, CustomStringConvertible {
    case pole = 0
    case loop = 1
    case junction = 2
    public var description: String { ["pole", "loop", "junction"][Int(rawValue)] }
}

/// A coordinate axis (for the octahedron's poles).
public enum Axis: Int32, Sendable, CaseIterable, CustomStringConvertible {
    case x = 0
    case y = 1
    case z = 2
    public var description: String { ["x", "y", "z"][Int(rawValue)] }
}

/// An edge by its two end vertices, as the library lists it.
public struct Edge: Hashable, Sendable, CustomStringConvertible {
    public var v0: Int
    public var v1: Int
    public init(_ v0: Int, _ v1: Int) {
        self.v0 = v0
        self.v1 = v1
    }
    public var description: String { "\(v0)-\(v1)" }
}

/// A skeleton arc: one per region, joining the nodes on its two sides
/// (smaller node first). Arc i is region i.
public struct SkeletonArc: Hashable, Sendable, CustomStringConvertible {
    public var node0: Int
    public var node1: Int
    public init(_ node0: Int, _ node1: Int) {
        self.node0 = node0
        self.node1 = node1
    }
    public var description: String { "node \(node0) - node \(node1)" }
}

/// The branch on one side of a rib loop (`Mesh.branch(from:to:)`): the
/// skeleton nodes, faces and vertices reached from that side without
/// crossing the loop, each ascending; the loop itself is in none of them.
public struct SkeletonBranch: Hashable, Sendable, CustomStringConvertible {
    public var nodes: [Int]
    public var faces: [Int]
    public var vertices: [Int]
    public init(nodes: [Int], faces: [Int], vertices: [Int]) {
        self.nodes = nodes
        self.faces = faces
        self.vertices = vertices
    }
    public var description: String {
        "SkeletonBranch(\(nodes.count) nodes, \(faces.count) faces, \(vertices.count) vertices)"
    }
}

/// The rib/spine label of one seed edge, for meshes whose labelling is
/// ambiguous without one (pure-quad tori, pure-triangle bipyramids).
public struct LabelSeed: Hashable, Sendable {
    public var vertexA: Int
    public var vertexB: Int
    public var kind: EdgeKind
    public init(_ vertexA: Int, _ vertexB: Int, kind: EdgeKind) {
        self.vertexA = vertexA
        self.vertexB = vertexB
        self.kind = kind
    }

    /// The C options struct; no seed when `seed` is nil.
    static func options(_ seed: LabelSeed?) -> pam_label_options {
        var o = pam_label_options()
        pam_label_options_init(&o)
        if let seed {
            o.seed_vertex_a = Int64(seed.vertexA)
            o.seed_vertex_b = Int64(seed.vertexB)
            o.seed_kind = pam_edge_kind(rawValue: numericCast(seed.kind.rawValue))
        }
        return o
    }
}

/// Element counts (`pam_counts`).
public struct Counts: Hashable, Sendable, CustomStringConvertible {
    public var vertices = 0, edges = 0, faces = 0
    public var triangles = 0, quads = 0
    public var ribEdges = 0, spineEdges = 0
    public var poles = 0
    public var regions = 0, polarRegions = 0, annularRegions = 0
    public var coregions = 0
    public var ribLoops = 0
    public var skeletonNodes = 0, skeletonArcs = 0

    public init() {}

    public var description: String {
        "\(vertices) vertices, \(edges) edges, \(faces) faces (\(triangles) triangles, \(quads) quads), "
            + "\(poles) poles, \(regions) regions, \(ribLoops) rib loops"
    }

    init(_ c: pam_counts) {
        vertices = c.vertices; edges = c.edges; faces = c.faces
        triangles = c.triangles; quads = c.quads
        ribEdges = c.rib_edges; spineEdges = c.spine_edges
        poles = c.poles
        regions = c.regions; polarRegions = c.polar_regions; annularRegions = c.annular_regions
        coregions = c.coregions
        ribLoops = c.rib_loops
        skeletonNodes = c.skeleton_nodes; skeletonArcs = c.skeleton_arcs
    }
}

/// The state of a mesh's undo journal (`pam_journal_info`).
public struct JournalInfo: Hashable, Sendable, CustomStringConvertible {
    public var undoSteps: Int
    public var redoSteps: Int
    /// Memory held by all steps.
    public var bytes: Int
    /// The oldest steps are dropped beyond this.
    public var budgetBytes: Int
    /// Open groups.
    public var groupDepth: Int

    public var description: String {
        "\(undoSteps) undo, \(redoSteps) redo steps, \(bytes) of \(budgetBytes) bytes, \(groupDepth) open groups"
    }
}
