// facedrive from C#: P/Invoke into libfacedrive.so (facedrive.h), as a Unity native plugin
// calls it. Copy this file into a project beside the library (Unity: Assets/Plugins).
//
//   using (var rig = new Facedrive.Rig("face.fdrig"))
//   using (var solver = new Facedrive.Solver(rig)) {
//       solver.Solve(features);            // 3 doubles per feature, the rig's order and units
//       solver.Deform(positions, normals); // 3 floats per vertex, into your arrays
//   }
//
// Failures throw Facedrive.FacedriveException with facedrive's message.
using System;
using System.Runtime.InteropServices;

namespace Facedrive {

public enum Status { Ok = 0, InvalidArgument = 1, InvalidInput = 2, IoError = 3, Singular = 4, Unsupported = 5, DeviceError = 6, OutOfMemory = 7, InternalError = 8 }

public class FacedriveException : Exception {
    public readonly Status Status;
    public FacedriveException(Status status, string message) : base(message) { Status = status; }
}

internal static class Native {
    const string Library = "facedrive";
    [DllImport(Library)] internal static extern uint fd_version();
    [DllImport(Library)] internal static extern IntPtr fd_version_string();
    [DllImport(Library)] internal static extern IntPtr fd_last_error();
    [DllImport(Library)] internal static extern Status fd_rig_load([MarshalAs(UnmanagedType.LPUTF8Str)] string path, out IntPtr rig);
    [DllImport(Library)] internal static extern void fd_rig_free(IntPtr rig);
    [DllImport(Library)] internal static extern IntPtr fd_rig_error(IntPtr rig);
    [DllImport(Library)] internal static extern uint fd_rig_vertex_count(IntPtr rig);
    [DllImport(Library)] internal static extern uint fd_rig_triangle_count(IntPtr rig);
    [DllImport(Library)] internal static extern Status fd_rig_rest_positions(IntPtr rig, [Out] float[] positions, UIntPtr count);
    [DllImport(Library)] internal static extern Status fd_rig_triangles(IntPtr rig, [Out] uint[] indices, UIntPtr count);
    [DllImport(Library)] internal static extern uint fd_rig_feature_count(IntPtr rig);
    [DllImport(Library)] internal static extern IntPtr fd_rig_feature_name(IntPtr rig, uint feature);
    [DllImport(Library)] internal static extern int fd_rig_feature_vertex(IntPtr rig, uint feature);
    [DllImport(Library)] internal static extern Status fd_rig_feature_rest(IntPtr rig, [Out] double[] positions, UIntPtr count);
    [DllImport(Library)] internal static extern uint fd_rig_shape_count(IntPtr rig);
    [DllImport(Library)] internal static extern IntPtr fd_rig_shape_name(IntPtr rig, uint shape);
    [DllImport(Library)] internal static extern IntPtr fd_rig_default_method(IntPtr rig);
    [DllImport(Library)] internal static extern Status fd_solver_create(IntPtr rig, [MarshalAs(UnmanagedType.LPUTF8Str)] string method, double alpha, out IntPtr solver);
    [DllImport(Library)] internal static extern void fd_solver_free(IntPtr solver);
    [DllImport(Library)] internal static extern IntPtr fd_solver_error(IntPtr solver);
    [DllImport(Library)] internal static extern IntPtr fd_solver_method(IntPtr solver);
    [DllImport(Library)] internal static extern Status fd_solver_solve(IntPtr solver, [In] double[] features, UIntPtr count);
    [DllImport(Library)] internal static extern Status fd_solver_weights(IntPtr solver, [Out] float[] weights, UIntPtr count);
    [DllImport(Library)] internal static extern Status fd_solver_deform(IntPtr solver, [Out] float[] positions, [Out] float[] normals, UIntPtr count);
    [DllImport(Library)] internal static extern void fd_solver_reset(IntPtr solver);

    internal static string Text(IntPtr p) { return p == IntPtr.Zero ? null : Marshal.PtrToStringAnsi(p); }
    internal static void Check(Status status, IntPtr message) {
        if (status != Status.Ok) throw new FacedriveException(status, Text(message));
    }
}

/// <summary>A loaded rig: a baked rig (.fdrig) or a rig file (its precompute runs now).</summary>
public sealed class Rig : IDisposable {
    internal IntPtr Handle;
    public Rig(string path) { Native.Check(Native.fd_rig_load(path, out Handle), Native.fd_last_error()); }
    public static string Version { get { return Native.Text(Native.fd_version_string()); } }
    public int VertexCount { get { return (int)Native.fd_rig_vertex_count(Live()); } }
    public int TriangleCount { get { return (int)Native.fd_rig_triangle_count(Live()); } }
    public int FeatureCount { get { return (int)Native.fd_rig_feature_count(Live()); } }
    public int ShapeCount { get { return (int)Native.fd_rig_shape_count(Live()); } }
    public string DefaultMethod { get { return Native.Text(Native.fd_rig_default_method(Live())); } }
    public string FeatureName(int i) { return Native.Text(Native.fd_rig_feature_name(Live(), (uint)i)); }
    public int FeatureVertex(int i) { return Native.fd_rig_feature_vertex(Live(), (uint)i); }
    public string ShapeName(int i) { return Native.Text(Native.fd_rig_shape_name(Live(), (uint)i)); }
    public float[] RestPositions() {
        var p = new float[3 * VertexCount];
        Native.Check(Native.fd_rig_rest_positions(Handle, p, (UIntPtr)p.Length), Native.fd_rig_error(Handle));
        return p;
    }
    public uint[] Triangles() {
        var t = new uint[3 * TriangleCount];
        Native.Check(Native.fd_rig_triangles(Handle, t, (UIntPtr)t.Length), Native.fd_rig_error(Handle));
        return t;
    }
    public double[] FeatureRest() {
        var p = new double[3 * FeatureCount];
        Native.Check(Native.fd_rig_feature_rest(Handle, p, (UIntPtr)p.Length), Native.fd_rig_error(Handle));
        return p;
    }
    internal IntPtr Live() {
        if (Handle == IntPtr.Zero) throw new ObjectDisposedException("Facedrive.Rig");
        return Handle;
    }
    public void Dispose() { Native.fd_rig_free(Handle); Handle = IntPtr.Zero; GC.SuppressFinalize(this); }
    ~Rig() { Native.fd_rig_free(Handle); }
}

/// <summary>A take's frame-by-frame solve on a rig, deformed on the CPU into managed arrays.</summary>
public sealed class Solver : IDisposable {
    IntPtr handle;
    /// <param name="method">null: the rig's default.</param><param name="alpha">below 0: the rig's, else 0.5.</param>
    public Solver(Rig rig, string method = null, double alpha = -1.0) {
        Native.Check(Native.fd_solver_create(rig.Live(), method, alpha, out handle), Native.fd_last_error());
    }
    public string Method { get { return Native.Text(Native.fd_solver_method(handle)); } }
    /// <summary>Target positions, 3 per feature; NaN for a missing feature.</summary>
    public void Solve(double[] features) { Native.Check(Native.fd_solver_solve(handle, features, (UIntPtr)features.Length), Native.fd_solver_error(handle)); }
    public void Weights(float[] weights) { Native.Check(Native.fd_solver_weights(handle, weights, (UIntPtr)weights.Length), Native.fd_solver_error(handle)); }
    /// <param name="normals">null: positions only.</param>
    public void Deform(float[] positions, float[] normals = null) {
        Native.Check(Native.fd_solver_deform(handle, positions, normals, (UIntPtr)positions.Length), Native.fd_solver_error(handle));
    }
    public void Reset() { Native.fd_solver_reset(handle); }
    public void Dispose() { Native.fd_solver_free(handle); handle = IntPtr.Zero; GC.SuppressFinalize(this); }
    ~Solver() { Native.fd_solver_free(handle); }
}

}  // namespace Facedrive
