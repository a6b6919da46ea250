// The orientation units' last step: r is a floor, so a quotient may exceed 2^F by one: clamp it
// to 1.0; put the moments' signs back; both moments zero give angle 0 (sin 0, cos 1).
// Combinational; the units register its outputs on their ports.
`default_nettype none
module sincos_output #(
    parameter integer F = 14
) (
    input  wire        [F:0]   quo_s,
    input  wire        [F:0]   quo_c,
    input  wire                s10,
    input  wire                s01,
    input  wire                zero,
    output wire signed [F+1:0] sin_v,
    output wire signed [F+1:0] cos_v
);
    localparam [F:0] ONE = 1 << F;
    wire [F:0] cs = quo_s > ONE ? ONE : quo_s;
    wire [F:0] cc = quo_c > ONE ? ONE : quo_c;
    wire signed [F+1:0] ps = $signed({1'b0, cs}), pc = $signed({1'b0, cc});
    assign sin_v = zero ? 0 : (s01 ? -ps : ps);
    assign cos_v = zero ? $signed({1'b0, ONE}) : (s10 ? -pc : pc);
endmodule
`default_nettype wire
