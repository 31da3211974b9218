# SPDX-License-Identifier: GPL-3.0-or-later
# NEVER RUN (no Julia where it was written). Run with
#   GRANULARGAS_LIB=/path/to/libgranulargas.so julia --project=bindings/julia bindings/julia/test/runtests.jl
# and compare examples/reference.jl's output with gg_reference_scenario's
# (bindings/fortran/tests/compare_reference.py C_PROGRAM julia --project=... examples/reference.jl).
using Test, GranularGas
const GG = GranularGas

@testset "layouts" begin
    @test sizeof(Config) == 128
    @test sizeof(Stats) == 120
    @test sizeof(GG.MeasureDef) == 144
    @test sizeof(Fit) == 88
    @test sizeof(CollisionEvent) == 56
    @test sizeof(CollisionDetail) == 168
    @test isbitstype(CollisionEvent) && isbitstype(CollisionDetail) && isbitstype(KickEvent)
end

@testset "errors" begin
    @test version() >= v"0.2.0"
    err = try
        Sim(Config(restitution = 1.5)); nothing
    catch e
        e
    end
    @test err isa GranularGasError && err.status == GG.GG_ERR_OUT_OF_RANGE && occursin("restitution", err.message)
    s = Sim(Config(n_particles = 256))
    @test_throws GranularGasError advance_until!(s, -1.0)
    @test !isempty(last_error(s))
    close(s)
    @test_throws GranularGasError stats(s)
end

@testset "observers" begin
    s = Sim(Config(n_particles = 256, mass = 2.0))
    seen = Ref(0); kicks = Ref(0); samples = Ref(0); details = Ref(0)
    kept = CollisionEvent[]
    observe_collisions!(ev -> (seen[] += length(ev); append!(kept, ev); :continue), s; batch = 64)
    observe_collision_details!(ev -> (details[] += length(ev); nothing), s; batch = 5, copy = true)
    observe_kicks!(ev -> (kicks[] += length(ev); nothing), s)
    observe_samples!((sim, sample) -> (samples[] += 1; @test size(positions(sim)) == (2, 256); nothing), s;
                     interval = 0.1)
    @test advance_until!(s, 0.5)
    st = stats(s)
    @test seen[] == st.collisions == details[] == length(kept)
    @test kicks[] == st.kicks == 250
    @test samples[] == 6
    @test abs(st.initial_kinetic_energy + st.energy_injected - st.energy_dissipated - st.kinetic_energy) <
          1e-12 * st.kinetic_energy
    # An exception in a callback stops the run and comes back from the advance call.
    id = observe_collisions!(ev -> error("boom"), s)
    err = try
        advance_time!(s, 1.0); nothing
    catch e
        e
    end
    @test err isa CallbackError && occursin("boom", sprint(showerror, err))
    remove_observer!(s, id)
    stopper = observe_collisions!(ev -> :stop, s)
    @test advance_time!(s, 1.0) == false
    remove_observer!(s, stopper)
end

@testset "state and checkpoints" begin
    s = Sim(Config(n_particles = 128))
    advance_time!(s, 0.2)
    v = velocities(s)
    set_velocities!(s, 2 .* v)
    @test velocities(s) == 2 .* v
    xy = positions(s); xy[:, 2] = xy[:, 1]
    @test_throws GranularGasError set_positions!(s, xy)
    @test validate(s) < GG.GG_OVERLAP_TOLERANCE
    m = collision_model(s); m.restitution = 0.9
    set_collision_model!(s, m)
    @test config(s).restitution == 0.9
    copy_ = load_buffer(save_buffer(s))
    advance_collisions!(s, 1000); advance_collisions!(copy_, 1000)
    @test stats(s).time == stats(copy_).time
    sub_xy, sub_v = disks(s, 3, 2)
    @test sub_xy == positions(s)[:, 4:5]
end

@testset "measurements and fits" begin
    s = Sim(Config(n_particles = 256))
    e = Measure(s, :energy; interval = 0.02)
    advance_time!(s, 2.0)
    @test length(result(e, "energy")) == 101
    @test scalar(e, "tau") > 0
    @test "energy" in result_names(e)
    @test_throws GranularGasError scalar(e, "no such result")
    d = Measure(Config(n_particles = 256), :collision_rate)
    feed_collisions!(d, [CollisionEvent(0.1k, 0, 1, 0.5, 0.5, 0.01, 1e-5) for k in 1:3])
    @test !isempty(result(d, "count"))
    eps = [0.1, 0.3, 0.5, 0.7, 0.9]
    f = fit_collision_rate(eps, 2 .+ 3 ./ (1 .- eps) .^ 0.5)
    @test abs(f.params[3] - 0.5) < 1e-6
end
