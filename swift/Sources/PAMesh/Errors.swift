// Status codes, rule violations and the error type every fallible call throws.
import CPAMesh

/// Mirrors `pam_status`. The numbers are stable across releases; a code this
/// package does not know yet (from a newer library) maps to `.unknown` and
/// the number is kept in `PAMError.code`.
public enum PAMStatus: Int32, Sendable, CaseIterable, CustomStringConvertible {
    case ok = 0
    case invalidArgument = -1
    case outOfRange = -2
    case bufferTooSmall = -3
    case invalidMesh = -4
    case notPAM = -5
    case ambiguousLabelling = -6
    case nonFinite = -7
    case io = -8
    case nothingToUndo = -9
    case nothingToRedo = -10
    case groupState = -11
    case cancelled = -12
    case outOfMemory = -13
    /// The scalar field cannot be sliced into a PAM (a degenerate critical
    /// point no level separates); the message says where.
    case conversionFailed = -14
    case internalError = -99
    /// A code newer than this package.
    case unknown = -2147483648

    /// Maps a raw code, sending codes this package does not know to `.unknown`.
    public init(code: Int32) {
        self = PAMStatus(rawValue: code) ?? .unknown
    }

    /// The C constant's name, e.g. "PAM_ERR_NOT_PAM", as the library spells it.
    public var description: String {
        String(cString: pam_status_name(pam_status(rawValue: numericCast(rawValue))))
    }
}

/// Mirrors `pam_rule`: the rule of Definition 1 (or a §3 consequence) that a
/// mesh breaks.
public enum PAMRule: Int32, Sendable, CaseIterable, CustomStringConvertible {
    case none = 0
    case faceDegree = 1
    case degenerateFace = 2
    case openBoundary = 3
    case nonManifoldEdge = 4
    case nonManifoldVertex = 5
    case quadNotInRing = 6
    case triangleNotInFan = 7
    case quadTriangleSpine = 8
    case ribAtPole = 9
    case notAlternating = 10
    case nonFinitePosition = 11
    case isolatedVertex = 12
    case empty = 13
    /// A rule newer than this package; `Violation.ruleCode` keeps the number.
    case unknown = -1

    /// The C constant's name, e.g. "PAM_RULE_QUAD_NOT_IN_RING".
    public var description: String {
        String(cString: pam_rule_name(pam_rule(rawValue: numericCast(rawValue))))
    }
}

/// Mirrors `pam_element`: what `Violation.ids` name.
public enum PAMElement: Int32, Sendable, CaseIterable, CustomStringConvertible {
    case none = 0
    case vertex = 1
    case edge = 2
    case face = 3
    case unknown = -1

    public var description: String {
        switch self {
        case .none: return "none"
        case .vertex: return "vertex"
        case .edge: return "edge"
        case .face: return "face"
        case .unknown: return "unknown element"
        }
    }
}

/// The first broken rule that validation found (`pam_violation`).
public struct Violation: Equatable, Sendable, CustomStringConvertible {
    public var rule: PAMRule
    /// The raw `pam_rule` number, meaningful even when `rule` is `.unknown`.
    public var ruleCode: Int32
    public var element: PAMElement
    /// One or two element ids (the C record's -1 placeholders are dropped).
    /// For meshes built from arrays they are input vertex/face indices.
    public var ids: [Int]
    public var message: String

    public init(rule: PAMRule, ruleCode: Int32, element: PAMElement, ids: [Int], message: String) {
        self.rule = rule
        self.ruleCode = ruleCode
        self.element = element
        self.ids = ids
        self.message = message
    }

    /// Reads a C record; nil when it names no rule (nothing was found).
    init?(_ v: pam_violation) {
        let code = Int32(truncatingIfNeeded: v.rule.rawValue)
        if code == 0 { return nil }
        rule = PAMRule(rawValue: code) ?? .unknown
        ruleCode = code
        element = PAMElement(rawValue: Int32(truncatingIfNeeded: v.element.rawValue)) ?? .unknown
        ids = [v.ids.0, v.ids.1].filter { $0 >= 0 }.map { Int($0) }
        message = withUnsafeBytes(of: v.message) { raw in
            // The library NUL-terminates; stop at the buffer's end regardless.
            let bytes = raw.prefix { $0 != 0 }
            return String(decoding: bytes, as: UTF8.self)
        }
    }

    /// The C constant's name of the rule, e.g. "PAM_RULE_QUAD_NOT_IN_RING".
    public var ruleName: String {
        String(cString: pam_rule_name(pam_rule(rawValue: numericCast(ruleCode))))
    }

    public var description: String {
        "\(ruleName) (\(element) \(ids.map(String.init).joined(separator: ", "))): \(message)"
    }
}

/// The error every fallible call throws: the status, the library's message
/// for the failed call (`pam_last_error_message`) and, when a mesh broke a
/// rule, the violation. (The long `async` calls also throw
/// `CancellationError` when their task is cancelled.)
public struct PAMError: Error, Sendable, CustomStringConvertible {
    public var status: PAMStatus
    /// The raw `pam_status` number, meaningful even when `status` is `.unknown`.
    public var code: Int32
    public var message: String
    public var violation: Violation?

    public init(status: PAMStatus, message: String, violation: Violation? = nil) {
        self.status = status
        self.code = status.rawValue
        self.message = message
        self.violation = violation
    }

    init(code: Int32, message: String, violation: Violation?) {
        self.status = PAMStatus(code: code)
        self.code = code
        self.message = message
        self.violation = violation
    }

    public var description: String {
        var text = "\(status) (\(code)): \(message)"
        if let violation { text += " [\(violation)]" }
        return text
    }
}

/// Throws for any status but PAM_OK. Must run straight after the C call: the
/// message is thread-local and the next pamesh call replaces it.
@inline(__always)
func check(_ status: pam_status, violation: pam_violation? = nil) throws {
    let code = Int32(truncatingIfNeeded: status.rawValue)
    if code == 0 { return }
    let message = String(cString: pam_last_error_message())
    throw PAMError(code: code, message: message, violation: violation.flatMap(Violation.init))
}

/// An argument rejected on the Swift side before reaching the library.
func invalidArgument(_ message: String) -> PAMError {
    PAMError(status: .invalidArgument, message: message)
}

/// A count or size that must fit the C API's uint32_t.
func uint32(_ value: Int, _ name: String) throws -> UInt32 {
    guard let v = UInt32(exactly: value) else {
        throw invalidArgument("\(name) = \(value) is outside 0...\(UInt32.max)")
    }
    return v
}

/// An element id of the Swift surface (`Int`) as the C API's `uint32_t`.
/// Negative ids and ids a `uint32_t` cannot hold are refused here with
/// `.outOfRange`, as the library refuses ids past the end.
func cid(_ id: Int, _ what: String) throws -> UInt32 {
    guard let v = UInt32(exactly: id) else {
        throw PAMError(status: .outOfRange, message: "\(what) \(id) is not an element id")
    }
    return v
}

/// `cid` for every id of a list.
func cids(_ ids: [Int], _ what: String) throws -> [UInt32] {
    try ids.map { try cid($0, what) }
}

/// Ids from the library as `Int`s.
func ints(_ ids: [UInt32]) -> [Int] {
    ids.map { Int($0) }
}

// Option defaults are defined once, in libpam: an argument left nil keeps
// the value `pam_<x>_options_init` put into the options struct, passed here
// as `libraryDefault`.

/// `value` as a `uint32_t`, or `libraryDefault` when it is nil.
func uint32(_ value: Int?, _ name: String, default libraryDefault: UInt32) throws -> UInt32 {
    guard let value else { return libraryDefault }
    return try uint32(value, name)
}

/// A C `int` flag: 1 or 0, or `libraryDefault` when `value` is nil.
func flag(_ value: Bool?, default libraryDefault: Int32) -> Int32 {
    guard let value else { return libraryDefault }
    return value ? 1 : 0
}
